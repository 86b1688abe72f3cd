//! Every invalid input to a validating constructor gets its typed error, whose message says
//! what was wrong and what is valid; no input makes the library panic.

use proptest::prelude::*;
use screwkin::prelude::*;

type B = Nalgebra<f64>;
const I3: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

#[test]
fn rotation_matrix_with_nan_or_infinity() {
    let mut m = I3;
    m[1][2] = f64::NAN;
    assert!(matches!(
        SO3::<B>::from_matrix(m),
        Err(Error::NonFinite { .. })
    ));
    m[1][2] = f64::INFINITY;
    let e = SO3::<B>::from_matrix(m).unwrap_err();
    assert!(matches!(e, Error::NonFinite { value, .. } if value == f64::INFINITY));
    assert!(e.to_string().contains("must be a finite number"), "{e}");
}

#[test]
fn non_orthonormal_matrix() {
    let m = [[1.0, 0.0, 0.0], [0.0, 1.001, 0.0], [0.0, 0.0, 1.0]];
    let e = SO3::<B>::from_matrix(m).unwrap_err();
    match e {
        Error::NotOrthonormal {
            deviation,
            tolerance,
        } => {
            assert!((deviation - 0.002001).abs() < 1e-9);
            assert!(tolerance < 1e-7);
        }
        other => panic!("expected NotOrthonormal, got {other:?}"),
    }
    assert!(e.to_string().contains("orthonormal columns"));
    let shear = [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        SO3::<B>::from_matrix(shear),
        Err(Error::NotOrthonormal { .. })
    ));
    let zero = [[0.0; 3]; 3];
    assert!(matches!(
        SO3::<B>::from_matrix(zero),
        Err(Error::NotOrthonormal { .. })
    ));
}

#[test]
fn reflection_matrix() {
    let m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    let e = SO3::<B>::from_matrix(m).unwrap_err();
    assert_eq!(e, Error::Reflection { determinant: -1.0 });
    assert!(e.to_string().contains("determinant +1"));
    let h = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    assert!(matches!(
        SE3::<B>::from_matrix(h),
        Err(Error::Reflection { .. })
    ));
}

#[test]
fn slightly_perturbed_rotation_is_accepted_and_reorthonormalised() {
    let r = SO3::<B>::from_axis_angle([0.0, 0.6, 0.8], 1.2)
        .unwrap()
        .rows();
    let mut m = r;
    m[0][0] += 1e-9;
    let fixed = SO3::<B>::from_matrix(m).unwrap();
    assert!(fixed.orthonormality_error() < 4.0 * f64::EPSILON);
    let d = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| (fixed.rows()[i][j] - r[i][j]).abs())
        .fold(0.0, f64::max);
    assert!(d < 2e-9);
}

#[test]
fn zero_non_unit_and_non_finite_axes() {
    assert_eq!(
        SO3::<B>::from_axis_angle([0.0, 0.0, 0.0], 1.0).unwrap_err(),
        Error::ZeroAxis {
            what: "the rotation axis"
        }
    );
    let e = SO3::<B>::from_axis_angle([0.0, 2.0, 0.0], 1.0).unwrap_err();
    assert!(matches!(e, Error::NonUnitAxis { norm, .. } if norm == 2.0));
    assert!(e.to_string().contains("pass a unit vector"));
    assert!(matches!(
        SO3::<B>::from_axis_angle([f64::NAN, 0.0, 1.0], 1.0),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        SO3::<B>::from_axis_angle([0.0, 0.0, 1.0], f64::INFINITY),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        SO3::<B>::from_axis_angle([0.0, 0.0, 1.0], f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        SO3::<B>::from_rotation_vector([0.0, f64::NEG_INFINITY, 1.0]),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn twist_constructors_check_axis_and_point() {
    assert_eq!(
        Twist::<B>::revolute([0.0; 3], [2.5, 0.0, 0.0]).unwrap_err(),
        Error::ZeroAxis {
            what: "the joint axis"
        }
    );
    assert!(matches!(
        Twist::<B>::revolute([1.0, 1.0, 0.0], [0.0; 3]),
        Err(Error::NonUnitAxis { .. })
    ));
    assert!(matches!(
        Twist::<B>::revolute([1.0, 0.0, 0.0], [0.0, f64::NAN, 0.0]),
        Err(Error::NonFinite {
            what: "the point on the joint axis",
            ..
        })
    ));
    assert!(matches!(
        Twist::<B>::revolute([f64::INFINITY, 0.0, 0.0], [0.0; 3]),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(
        Twist::<B>::prismatic([0.0; 3]).unwrap_err(),
        Error::ZeroAxis {
            what: "the joint direction"
        }
    );
    assert!(matches!(
        Twist::<B>::prismatic([0.0, 0.0, 3.0]),
        Err(Error::NonUnitAxis { .. })
    ));
    assert!(matches!(
        Twist::<B>::new([0.0, f64::NAN, 0.0], [0.0; 3]),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn homogeneous_matrix_checks() {
    let mut h = [
        [1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 2.0],
        [0.0, 0.0, 1.0, 3.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    assert!(SE3::<B>::from_matrix(h).is_ok());
    h[3] = [0.0, 0.0, 0.1, 1.0];
    let e = SE3::<B>::from_matrix(h).unwrap_err();
    assert_eq!(
        e,
        Error::NotHomogeneous {
            row: [0.0, 0.0, 0.1, 1.0]
        }
    );
    assert!(e.to_string().contains("[0, 0, 0, 1]"));
    h[3] = [0.0, 0.0, 0.0, 1.0];
    h[1][3] = f64::NAN;
    assert!(matches!(
        SE3::<B>::from_matrix(h),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        SE3::<B>::from_translation([1.0, f64::INFINITY, 0.0]),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn quaternion_checks() {
    assert!(matches!(
        SO3::<B>::from_quaternion_wxyz([0.0; 4]),
        Err(Error::ZeroAxis { .. })
    ));
    assert!(matches!(
        SO3::<B>::from_quaternion_wxyz([2.0, 0.0, 0.0, 0.0]),
        Err(Error::NonUnitAxis { .. })
    ));
    assert!(matches!(
        SO3::<B>::from_quaternion_wxyz([f64::NAN, 0.0, 0.0, 0.0]),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn f32_constructors_check_too() {
    assert!(matches!(
        SO3::<Faer<f32>>::from_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]),
        Err(Error::Reflection { .. })
    ));
    assert!(matches!(
        Twist::<Faer<f32>>::revolute([0.0, 0.5, 0.0], [0.0; 3]),
        Err(Error::NonUnitAxis { .. })
    ));
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e3..1e3f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => any::<f64>(),
    ]
}

proptest! {
    /// Arbitrary numbers, NaN and infinities included: every constructor returns Ok or a
    /// typed error, and whatever it accepts is a valid element.
    #[test]
    fn no_input_makes_a_constructor_panic(m in proptest::array::uniform4(proptest::array::uniform4(any_f64())), a in proptest::array::uniform3(any_f64()), s in any_f64()) {
        let r3: [[f64; 3]; 3] = std::array::from_fn(|i| [m[i][0], m[i][1], m[i][2]]);
        if let Ok(r) = SO3::<B>::from_matrix(r3) {
            prop_assert!(r.orthonormality_error() < 1e-14);
        }
        let _ = SE3::<B>::from_matrix(m);
        if let Ok(r) = SO3::<B>::from_axis_angle(a, s) {
            prop_assert!(r.orthonormality_error() < 1e-14);
        }
        let _ = SO3::<B>::from_rotation_vector(a);
        let _ = SO3::<B>::from_quaternion_wxyz(m[0]);
        let _ = Twist::<B>::revolute(a, [s, s, s]);
        let _ = Twist::<B>::prismatic(a);
        let _ = Twist::<B>::new(a, [s, 0.0, 1.0]);
    }
}
