//! Each file in `tests/ui/` is one mistake a user makes; the committed `.stderr` beside it
//! is the error they see. Regenerate with `TRYBUILD=overwrite cargo test -p cga-tests
//! --test compile_fail` and read every changed message before committing it.

#[test]
fn user_mistakes_are_compile_errors() {
    trybuild::TestCases::new().compile_fail("ui/*.rs");
}
