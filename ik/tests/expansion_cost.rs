//! The solver block's expansion may not grow: a change to the macro or the block that adds
//! operations fails here. (Lower them and lower these bounds.)

#[test]
fn the_solver_block_costs_no_more_than_today() {
    // Full symbolic simplification of the paper's algorithm (the design notes): 82 mul,
    // 42 add, 5 div, 7 sqrt, one sin/cos pair. Today's bounds are below every one of them.
    let ops = ik::EXPANSION.operations;
    println!("{}", ops);
    assert!(ops.multiplications <= 58, "{ops}");
    assert!(ops.additions <= 27, "{ops}");
    assert!(ops.divisions <= 4, "{ops}");
    assert!(ops.square_roots <= 4, "{ops}");
    // The block takes cos θ and sin θ: the solver computes them with one sin_cos call.
    assert!(ops.trigonometric == 0, "{ops}");
    assert!(ops.sign_functions == 0 && ops.comparisons <= 11, "{ops}");
}

#[test]
fn the_expansion_is_straight_line_scalar_code() {
    let source = ik::EXPANSION.source;
    for forbidden in ["Multivector", "for ", "while ", "loop", "if ", "match "] {
        assert!(!source.contains(forbidden), "`{forbidden}` in the solver's expansion");
    }
    assert!(source.lines().all(|l| l.starts_with("let t") || l.starts_with("(::cga_core::Rotor")));
}
