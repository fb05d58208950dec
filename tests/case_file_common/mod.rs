//! Helpers shared by the issue-7 test files (each includes this module; not every file uses
//! every helper).
#![allow(dead_code)]

pub mod contract;
