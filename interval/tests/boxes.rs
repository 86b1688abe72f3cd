//! `fk_box`: the enclosure of the Robonova leg's foot pose over a box of joint angles holds
//! the enclosure at every sampled point of the box (inclusion isotonicity, the property a
//! Krawczyk test rests on), and is narrow: its width grows with the box, about linearly.
//! A box "enclosure" from the midpoint's plain cosines and sines fails the same check.

use proptest::prelude::*;
use screwkin::backend::{Arrays, Field};
use screwkin_interval::{fk_box, Iv};

type B = Arrays<Iv>;

fn leg() -> screwkin::chain::Chain<B> {
    screwkin::robonova::model::robonova_right_leg::<B>()
}

/// The largest width of the pose's entries.
fn width(g: &screwkin::lie::SE3<B>) -> f64 {
    g.rows()
        .iter()
        .flatten()
        .map(|x| x.width())
        .fold(0.0, f64::max)
}

/// Whether every entry of `inner` lies in the same entry of `outer`.
fn within(inner: &screwkin::lie::SE3<B>, outer: &screwkin::lie::SE3<B>) -> bool {
    let (a, b) = (inner.rows(), outer.rows());
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .all(|(x, y)| x.subset(*y))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn the_box_enclosure_holds_every_point_of_the_box(
        q in prop::collection::vec(-1.5f64..1.5, 5),
        r in prop::sample::select(vec![1e-9, 1e-6, 1e-3]),
        u in prop::collection::vec(prop::collection::vec(-1.0f64..=1.0, 5), 8),
    ) {
        let chain = leg();
        let outer = fk_box(&chain, &q, r).unwrap();
        for t in &u {
            let p: Vec<f64> = q.iter().zip(t).map(|(x, t)| x + t * r).collect();
            let inner = fk_box(&chain, &p, 0.0).unwrap();
            prop_assert!(within(&inner, &outer), "{p:?} in {q:?} +- {r}");
        }
        // Narrow: the foot moves by at most about the leg's length (19 cm) per radian of
        // each joint, so the box's true image is about 2 x 19 x 5 r wide; interval
        // arithmetic overestimates it (each (cos, sin) pair is enclosed independently), and
        // 100 cm per radian of radius and joint bounds the enclosure here, rounding included.
        prop_assert!(width(&outer) <= 100.0 * 5.0 * r + 1e-12, "{:e} for r = {r:e}", width(&outer));
    }
}

/// From the midpoint's plain `f64` cosines and sines as point intervals, the "enclosure" of a
/// box of radius 1e-3 misses its corners: the check above would catch a box enclosure that
/// is not one.
#[test]
fn a_midpoint_enclosure_misses_the_corners() {
    let chain = leg();
    let q = [0.3, -0.4, 0.8, -0.2, 0.1];
    let cs: Vec<(Iv, Iv)> = q
        .iter()
        .map(|&x: &f64| (Iv::lit(x.cos()), Iv::lit(x.sin())))
        .collect();
    let fake = chain.fk_space_cos_sin(&cs).unwrap();
    let corner: Vec<f64> = q.iter().map(|x| x + 1e-3).collect();
    let inner = fk_box(&chain, &corner, 0.0).unwrap();
    assert!(!within(&inner, &fake));
    assert!(within(&inner, &fk_box(&chain, &q, 1e-3).unwrap()));
}

/// A bad radius is an error, not a wrong enclosure.
#[test]
fn a_bad_radius_is_refused() {
    let chain = leg();
    for r in [-1e-3, f64::NAN, f64::INFINITY] {
        assert!(fk_box(&chain, &[0.0; 5], r).is_err(), "{r}");
    }
    assert!(fk_box(&chain, &[0.0; 4], 1e-3).is_err());
}

/// The space Jacobian's enclosure over a box holds the enclosure at every sampled point of
/// it, and at a point (radius 0) its midpoint agrees with the library's `f64` space
/// Jacobian (`Chain::space_jacobian`, computed from the angles by libm's sine and cosine and
/// the prefix products) to 1e-12.
#[test]
fn the_jacobian_box_holds_its_points_and_agrees_with_the_library() {
    use screwkin::lie::TangentVector;
    use screwkin_interval::space_jacobian_box;
    let chain = leg();
    let float = screwkin::robonova::model::robonova_right_leg::<Arrays<f64>>();
    let mut rng = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..32 {
        let q: Vec<f64> = (0..5).map(|_| 1.5 * next()).collect();
        let r = 1e-4;
        let outer = space_jacobian_box(&chain, &q, r).unwrap();
        let p: Vec<f64> = q.iter().map(|x| x + r * next()).collect();
        let inner = space_jacobian_box(&chain, &p, 0.0).unwrap();
        let exact = float.space_jacobian(&p).unwrap();
        for ((o, i), e) in outer.iter().zip(&inner).zip(&exact) {
            for k in 0..6 {
                assert!(i.coord(k).subset(o.coord(k)), "{p:?}, column entry {k}");
                let m = i.coord(k).to_f64_approx();
                assert!((m - e.coord(k)).abs() < 1e-12, "{m} vs {}", e.coord(k));
            }
        }
    }
    assert!(space_jacobian_box(&chain, &[0.0; 5], -1.0).is_err());
}
