//! The printed quantities and how MATLAB displays them, shared by the table and its
//! explainers (a leaf: it imports neither).

use std::collections::BTreeMap;

/// The hypothesis of 4.2.1's virtual ankle roll point: this offset from the foot (cm, in the
/// foot's frame), 1 cm below the sole, instead of the text's 1 cm above it.
pub(crate) const BELOW_SOLE_CM: [f64; 3] = [0.0, 0.0, -1.0];

/// One printed quantity of the thesis.
#[derive(Clone, Debug, PartialEq)]
pub struct Printed {
    /// Section, e.g. `"4.2.3"`.
    pub section: String,
    /// Equation number, e.g. `"70"`.
    pub equation: String,
    /// What it is, e.g. `"theta3_deg"` or `"g(theta)"`.
    pub quantity: String,
    /// The printed entries, as printed (row-major).
    pub printed: Vec<String>,
    /// The shape: `[n]` for a vector, `[rows, columns]` for a matrix.
    pub shape: Vec<usize>,
    /// `"printed"` (in an equation), or where the value comes from when it is not: `"text:
    /// ..."` (stated in the prose) or `"derived: ..."` (not printed as a number).
    pub source: String,
}

pub(crate) type Values = BTreeMap<String, Vec<f64>>;

pub(crate) fn key(section: &str, equation: &str, quantity: &str) -> String {
    format!("{section}|{equation}|{quantity}")
}

/// The decimals MATLAB's `format short` displays: four. The thesis's typist dropped trailing
/// zeros (the same matrix shows `0.6428` beside `-0.766`; `0.022` is the `0.0220` of a
/// computed `0.021974`), so a printed entry is read as its value padded to four decimals.
pub const PRINTED_DECIMALS: usize = 4;

/// How MATLAB's `format short` displays `x`: rounded to four decimals (correctly, from the
/// binary value), `-0.0000` shown as `0.0000`.
pub fn displayed(x: f64) -> String {
    let t = format!("{:.*}", PRINTED_DECIMALS, x);
    match t.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => t,
    }
}

/// Whether `x` displays as the printed entry `printed` (read as its value with four
/// decimals): every printed digit matches.
pub fn shows_as(x: f64, printed: &str) -> bool {
    match printed.trim().parse::<f64>() {
        Ok(p) => x.is_finite() && displayed(x) == displayed(p),
        Err(_) => false,
    }
}

/// Whether every entry of `values` displays as the printed entry beside it.
pub fn shows_all(values: &[f64], printed: &[String]) -> bool {
    values.len() == printed.len() && values.iter().zip(printed).all(|(x, p)| shows_as(*x, p))
}

pub(crate) fn shown(values: &[f64], decimals: usize) -> String {
    let parts: Vec<String> = values
        .iter()
        .map(|x| {
            let t = format!("{:.*}", decimals, x);
            // A value that rounds to zero is shown without a sign.
            match t.strip_prefix('-') {
                Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
                _ => t,
            }
        })
        .collect();
    format!("[{}]", parts.join(" "))
}

/// Names entries by (row, column) for a matrix, by position for a vector.
pub(crate) fn entries(p: &Printed, idx: &[usize]) -> String {
    let names: Vec<String> = idx
        .iter()
        .map(|&i| match p.shape.as_slice() {
            [_, cols] if *cols > 0 => format!("({},{})", i / cols + 1, i % cols + 1),
            _ => format!("{}", i + 1),
        })
        .collect();
    names.join(", ")
}

/// Our values under the hypotheses that change an input, computed once.
pub(crate) struct Alternatives {
    /// The unreachable targets replaced by the points reached.
    pub reached: Values,
    /// The walk with h7 as the text and the state \[119\] describe it.
    pub h7: Values,
    /// The lateral plane's second point below the sole.
    pub below: Values,
    /// Ours: the converged recursion, the inputs as given.
    pub converged: Values,
    /// The two sagittal targets exchanged.
    pub swapped: Values,
    /// Under the adopted stopping rule of the recursion.
    pub model: Values,
    /// The adopted rule, as the explanations name it.
    pub model_name: String,
    /// Under a fixed count of passes, 1 to [`MAX_PASSES`] (for the "tried" lists).
    pub by_passes: Vec<(usize, Values)>,
}

/// The sections whose values come from the recursion.
pub(crate) fn is_iterative(section: &str) -> bool {
    matches!(section, "4.2.5" | "4.2.6" | "4.3" | "5")
}

/// The largest fixed pass count the model search tries.
pub const MAX_PASSES: usize = 40;
