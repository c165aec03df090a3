//! The evaluation of the `attitude` crate, shared by its examples, tests, firmware harness and
//! CI tools (not published): the BROAD trial loader and error metric, running a filter over a
//! trial, the filter specs and command line of the `broad` example, the accuracy sweep, the
//! `euler` example's line parser, the benchmark inputs and the firmware's reference-vector check.
//!
//! The `no_std` core (the BROAD [`Sample`](sample::Sample), the [`metric`], the firmware's
//! [`slice`](mod@slice) and [`slice_run`], the [`reference`](mod@reference) check, the [`euler_line`] parser and the update
//! [`tally`]) builds without the default `std` feature, so the firmware uses the same code as the
//! host. The loader, runs, command line, plot, sweep and benchmark inputs need `std`.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod euler_line;
pub mod metric;
pub mod reference;
pub mod sample;
pub mod slice;
pub mod slice_run;
pub mod tally;

#[cfg(feature = "std")]
pub mod args;
#[cfg(feature = "std")]
pub mod bench_inputs;
#[cfg(feature = "std")]
pub mod filters;
#[cfg(feature = "std")]
pub mod frame;
#[cfg(feature = "std")]
pub mod interleave;
#[cfg(feature = "std")]
pub mod plot;
#[cfg(feature = "std")]
pub mod run;
#[cfg(feature = "std")]
pub mod sweep;
#[cfg(feature = "std")]
pub mod trial;
