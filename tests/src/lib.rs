//! Shared helpers of the workspace tests (the tests themselves live in `tests/`).
