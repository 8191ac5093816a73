//! Placeholder until the firmware core lands (see bench.rs for the board layer in use).
#![no_std]
#![no_main]
use tinylidar_qemu_m0 as _;
use cortex_m_rt::entry;
#[entry]
fn main() -> ! {
    loop {}
}
