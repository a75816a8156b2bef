//! What a `cga!` block expands to, as data (see [`cga_expansion!`](crate::cga_expansion)).

use core::fmt;

/// The scalar operations a block performs at run time, counted in its generated code.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OperationCount {
    /// Additions and subtractions.
    pub additions: usize,
    /// Multiplications (by constants too).
    pub multiplications: usize,
    /// Divisions.
    pub divisions: usize,
    /// Square roots.
    pub square_roots: usize,
    /// Negations (usually folded into neighbouring operations by the compiler).
    pub negations: usize,
    /// Transcendental calls: `sin`, `cos`, `atan2` and `exp`.
    pub trigonometric: usize,
    /// `abs` and `signum` calls.
    pub sign_functions: usize,
    /// `max`, `min` and `select` calls.
    pub comparisons: usize,
}

/// The generated code of a `cga!` block and its cost.
///
/// ```
/// use cga_core::cga_expansion;
///
/// let expansion = cga_expansion! {
///     let p = up(x, y, z);
///     p << p
/// };
/// // A conformal point is null: the whole block folds to the constant 0 — through the name
/// // the macro gave p's einf coefficient ½(x² + y² + z²), which `choices` reports.
/// assert_eq!(expansion.source, "T::from_f64(0.0)");
/// assert_eq!(expansion.operations.multiplications, 0);
/// assert_eq!(expansion.choices, "`p`: the sum in einf named (computed once, then multiplied as a number)");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Expansion {
    /// The body of the generated function: one `let` per line (with why it is one: used
    /// several times, a division or a call), then the value. `T` is the scalar type; inputs keep
    /// their names.
    pub source: &'static str,
    /// What the macro chose to name without being asked, and why: one line per `let` whose
    /// coefficients it named (empty if none).
    pub choices: &'static str,
    /// What the body costs.
    pub operations: OperationCount,
}

impl fmt::Display for OperationCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} mul, {} add, {} div, {} sqrt, {} sin/cos, {} abs/signum, {} max/min, {} neg",
            self.multiplications,
            self.additions,
            self.divisions,
            self.square_roots,
            self.trigonometric,
            self.sign_functions,
            self.comparisons,
            self.negations
        )
    }
}

impl fmt::Display for Expansion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.source)?;
        for choice in self.choices.lines() {
            writeln!(f, "// named: {choice}")?;
        }
        write!(f, "// {}", self.operations)
    }
}
