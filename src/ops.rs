//! Operators and inverses on quaternions.
