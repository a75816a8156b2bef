//! The built-in function vocabulary, in one table: every function a block can call, its
//! arities, and — for the scalar functions that stay in the generated code — the
//! `cga_core::Scalar` method that computes them at run time and how an expansion counts them.
//! A call is parsed by its name alone; the expander looks the name up here and dispatches on
//! [`Builtin`]; the symbolic atoms and the emitted graph carry a [`ScalarFunction`].

/// A scalar function that stays in the generated code as a call of a `cga_core::Scalar`
/// method (every other built-in is expanded away).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub enum ScalarFunction {
    Sqrt,
    Abs,
    Signum,
    Sin,
    Cos,
    /// `atan2(y, x)`: the angle of `(x, y)`.
    Atan2,
    /// `eˣ`, of a scalar `exp(x)` and inside `exp` of a boost (`cosh`, `sinh`).
    Exp,
    /// The scalar type's machine epsilon (no arguments), for tolerances that depend on the
    /// precision; not callable from a block.
    Epsilon,
    Max,
    Min,
    /// `select(c, a, b)`: `a` where `c ≥ 0`, else `b`.
    Select,
}

/// Which field of the expansion's operation count a scalar function adds to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Cost {
    SquareRoot,
    Trigonometric,
    Sign,
    Comparison,
    /// A constant of the scalar type: not counted.
    Free,
}

impl ScalarFunction {
    /// The `cga_core::Scalar` method the generated code calls (`T::sqrt(x)`, …).
    pub fn method(self) -> &'static str {
        match self {
            ScalarFunction::Sqrt => "sqrt",
            ScalarFunction::Abs => "abs",
            ScalarFunction::Signum => "signum",
            ScalarFunction::Sin => "sin",
            ScalarFunction::Cos => "cos",
            ScalarFunction::Atan2 => "atan2",
            ScalarFunction::Exp => "exp",
            ScalarFunction::Epsilon => "epsilon",
            ScalarFunction::Max => "max",
            ScalarFunction::Min => "min",
            ScalarFunction::Select => "select",
        }
    }

    /// How an expansion counts a call.
    pub fn cost(self) -> Cost {
        match self {
            ScalarFunction::Sqrt => Cost::SquareRoot,
            ScalarFunction::Sin | ScalarFunction::Cos | ScalarFunction::Atan2 | ScalarFunction::Exp => {
                Cost::Trigonometric
            }
            ScalarFunction::Abs | ScalarFunction::Signum => Cost::Sign,
            ScalarFunction::Max | ScalarFunction::Min | ScalarFunction::Select => Cost::Comparison,
            ScalarFunction::Epsilon => Cost::Free,
        }
    }
}

/// What a built-in function does; the expander has one arm per variant.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Builtin {
    Dual,
    Undual,
    Reverse,
    Grade,
    /// `scalar(x)`, the grade-0 part.
    ScalarPart,
    Up,
    Down,
    Cut,
    Unit,
    Norm,
    /// `x / norm(x)`.
    Normalize,
    Inverse,
    /// `sandwich(v, x) = v x ~v`, of a versor `v` typed as `x`'s grades.
    Sandwich,
    /// `commutator(a, b) = ½(a b − b a)`.
    Commutator,
    /// `project(a, b) = (a ⌋ b) ⌋ b⁻¹`, the projection of the blade `a` onto the blade `b`.
    Project,
    /// `reject(a, b) = a − project(a, b)`.
    Reject,
    /// The exponential of a rotation or motion bivector (a rotor, translator or motor).
    Exp,
    /// The logarithm of a unit motor (rotor, translator), the inverse of `Exp`.
    Log,
    /// A function of scalars that stays in the generated code.
    Scalar(ScalarFunction),
}

/// One row of the table.
pub struct Function {
    /// The name a block calls it by.
    pub name: &'static str,
    /// What it does.
    pub builtin: Builtin,
    /// The argument counts it accepts.
    pub arities: &'static [usize],
    /// The argument counts in words, for the error on a wrong count.
    pub expected: &'static str,
}

/// Every built-in function, in the order the errors list them.
pub const FUNCTIONS: &[Function] = &[
    Function { name: "dual", builtin: Builtin::Dual, arities: &[1], expected: "1" },
    Function { name: "undual", builtin: Builtin::Undual, arities: &[1], expected: "1" },
    Function { name: "reverse", builtin: Builtin::Reverse, arities: &[1], expected: "1" },
    Function {
        name: "grade",
        builtin: Builtin::Grade,
        arities: &[2, 3, 4, 5, 6, 7],
        expected: "2 to 7 (a value and its grades)",
    },
    Function { name: "scalar", builtin: Builtin::ScalarPart, arities: &[1], expected: "1" },
    Function { name: "up", builtin: Builtin::Up, arities: &[3, 1], expected: "3 (x, y, z) or 1 (a Vector)" },
    Function { name: "down", builtin: Builtin::Down, arities: &[1], expected: "1" },
    Function { name: "cut", builtin: Builtin::Cut, arities: &[1], expected: "1" },
    Function {
        name: "unit",
        builtin: Builtin::Unit,
        arities: &[1, 2],
        expected: "1 (a unit vector) or 2 (a vector and its length)",
    },
    scalar("sqrt", ScalarFunction::Sqrt, 1),
    scalar("abs", ScalarFunction::Abs, 1),
    scalar("signum", ScalarFunction::Signum, 1),
    scalar("sin", ScalarFunction::Sin, 1),
    scalar("cos", ScalarFunction::Cos, 1),
    scalar("atan2", ScalarFunction::Atan2, 2),
    scalar("max", ScalarFunction::Max, 2),
    scalar("min", ScalarFunction::Min, 2),
    scalar("select", ScalarFunction::Select, 3),
    Function { name: "norm", builtin: Builtin::Norm, arities: &[1], expected: "1" },
    Function { name: "normalize", builtin: Builtin::Normalize, arities: &[1], expected: "1" },
    Function { name: "inverse", builtin: Builtin::Inverse, arities: &[1], expected: "1" },
    Function {
        name: "sandwich",
        builtin: Builtin::Sandwich,
        arities: &[2],
        expected: "2 (the versor and the value it applies to)",
    },
    Function { name: "commutator", builtin: Builtin::Commutator, arities: &[2], expected: "2" },
    Function {
        name: "project",
        builtin: Builtin::Project,
        arities: &[2],
        expected: "2 (the blade and the blade to project onto)",
    },
    Function {
        name: "reject",
        builtin: Builtin::Reject,
        arities: &[2],
        expected: "2 (the blade and the blade to reject from)",
    },
    Function { name: "exp", builtin: Builtin::Exp, arities: &[1], expected: "1" },
    Function { name: "log", builtin: Builtin::Log, arities: &[1], expected: "1" },
];

/// A row for a scalar function of `arity` (1 to 3) scalars.
const fn scalar(name: &'static str, function: ScalarFunction, arity: usize) -> Function {
    let (arities, expected): (&'static [usize], &'static str) = match arity {
        1 => (&[1], "1"),
        2 => (&[2], "2"),
        _ => (&[3], "3"),
    };
    Function { name, builtin: Builtin::Scalar(function), arities, expected }
}

/// The function called `name`, if it is a built-in.
pub fn lookup(name: &str) -> Option<&'static Function> {
    FUNCTIONS.iter().find(|function| function.name == name)
}

/// The names, comma-separated, for the unknown-function error.
pub fn names() -> String {
    FUNCTIONS.iter().map(|function| function.name).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_scalar_function_has_one_row_and_its_method_is_its_name() {
        for function in [
            ScalarFunction::Sqrt,
            ScalarFunction::Abs,
            ScalarFunction::Signum,
            ScalarFunction::Sin,
            ScalarFunction::Cos,
            ScalarFunction::Max,
            ScalarFunction::Min,
            ScalarFunction::Select,
        ] {
            let rows: Vec<&Function> = FUNCTIONS.iter().filter(|f| f.builtin == Builtin::Scalar(function)).collect();
            assert_eq!(rows.len(), 1, "{function:?}");
            assert_eq!(rows[0].name, function.method());
        }
        let mut names: Vec<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), FUNCTIONS.len(), "a name is listed twice");
        assert_eq!(lookup("select").map(|f| f.arities), Some(&[3][..]));
    }
}
