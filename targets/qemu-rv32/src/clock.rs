//! The machine timer, `mtime`, as the firmware core's microsecond clock.
//!
//! `mtime` is a free-running 64-bit counter in the ACLINT (QEMU: hw/intc/riscv_aclint.c), at
//! 10 MHz on `virt` (`RISCV_ACLINT_DEFAULT_TIMEBASE_FREQ`; the device tree's `timebase-frequency`).
//! It needs no set-up and no interrupt: 64 bits at 10 MHz wrap after 58 000 years.

use core::ptr;

/// `mtime` on `virt`: the CLINT at 0x0200_0000, its timer after the 16 KiB of software-interrupt
/// registers, `mtime` at offset 0x7FF8 of the timer.
const MTIME: usize = 0x0200_BFF8;
/// mtime ticks per second and per microsecond.
pub const MTIME_HZ: u64 = 10_000_000;
pub const TICKS_PER_US: u64 = MTIME_HZ / 1_000_000;

/// The machine timer; the firmware core's `Clock`.
pub struct MtimeClock {
    _private: (),
}

impl MtimeClock {
    /// The clock (mtime runs from reset; nothing to start).
    pub const fn new() -> Self {
        MtimeClock { _private: () }
    }

    /// mtime ticks since reset.
    pub fn ticks(&self) -> u64 {
        // A 32-bit core reads the 64-bit counter in two halves; if the high half changed between
        // them, the low half wrapped in between, so read again.
        loop {
            let high = read_word(MTIME + 4);
            let low = read_word(MTIME);
            if read_word(MTIME + 4) == high {
                return (u64::from(high) << 32) | u64::from(low);
            }
        }
    }

    /// Microseconds since reset.
    pub fn now_us(&self) -> u64 {
        self.ticks() / TICKS_PER_US
    }
}

impl Default for MtimeClock {
    fn default() -> Self {
        Self::new()
    }
}

fn read_word(address: usize) -> u32 {
    // SAFETY: `address` is one of mtime's two 32-bit halves, always mapped on this machine; a read
    // has no side effect.
    unsafe { ptr::read_volatile(address as *const u32) }
}

impl tinylidar_runtime::firmware::Clock for MtimeClock {
    fn now_us(&mut self) -> u64 {
        MtimeClock::now_us(self)
    }
}
