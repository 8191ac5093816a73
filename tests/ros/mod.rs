//! Shared code of the Jetson ROS node's tests (tests/jetson*.rs).

#![allow(dead_code)] // each test binary uses a part

pub mod jetson;
pub mod node;
