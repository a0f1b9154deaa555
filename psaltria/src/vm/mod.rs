//! The virtual machine: IR definition, executor, intrinsics.

pub mod exec;
pub(crate) mod intrinsics;
pub mod ir;
mod libc;
pub(crate) mod memory;
mod printf;
mod streams;
