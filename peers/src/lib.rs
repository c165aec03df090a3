//! The peer comparisons of the `attitude` crate (not published): the same task computed by
//! glam, nalgebra, quaternion-core and micromath, for the criterion and interleaved benchmarks,
//! the instruction counts and the parity tests. Their heavy dependencies live here, so that the
//! root crate's examples and tests never compile them.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod zyx;
