//! SysTick as a 64-bit tick counter and the firmware core's microsecond clock.
//!
//! SysTick is a 24-bit down-counter on the core clock; its exception counts the wraps, and a reading
//! combines the wrap count with the counter. At 25 MHz it wraps every 0.67 s, far more often than
//! the firmware could miss one (it never masks interrupts).

use core::sync::atomic::{AtomicU32, Ordering};

use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_rt::exception;

/// SysTick counts down from this to 0, then reloads: 2^24 ticks per wrap.
const RELOAD: u32 = 0x00FF_FFFF;
const TICKS_PER_WRAP: u64 = RELOAD as u64 + 1;
/// Core clock ticks per microsecond.
pub const TICKS_PER_US: u64 = crate::CORE_CLOCK_HZ as u64 / 1_000_000;

/// SysTick wraps so far. Written only by the SysTick exception (a load and a store: ARMv6-M has
/// no atomic read-modify-write, and nothing else writes it).
static WRAPS: AtomicU32 = AtomicU32::new(0);

#[exception]
fn SysTick() {
    WRAPS.store(WRAPS.load(Ordering::Relaxed).wrapping_add(1), Ordering::Relaxed);
}

/// The running SysTick; the firmware core's `Clock`.
pub struct SysTickClock {
    _syst: SYST,
}

impl SysTickClock {
    /// Starts SysTick on the core clock, with its wrap exception.
    pub fn start(mut syst: SYST) -> Self {
        syst.disable_counter();
        syst.set_clock_source(SystClkSource::Core);
        syst.set_reload(RELOAD);
        syst.clear_current();
        syst.enable_interrupt();
        syst.enable_counter();
        SysTickClock { _syst: syst }
    }

    /// Core clock ticks since [`SysTickClock::start`].
    pub fn ticks(&self) -> u64 {
        loop {
            let wraps = WRAPS.load(Ordering::Relaxed);
            let counter = SYST::get_current();
            // A wrap between the two reads runs the exception at once (interrupts are never
            // masked), so an unchanged count means `counter` belongs to `wraps`.
            if WRAPS.load(Ordering::Relaxed) == wraps {
                // The counter runs RELOAD, ..., 1, 0 and wraps (the exception) as it reaches 0, so
                // 0 is the first tick of the next period, already counted in `wraps`.
                let in_period = if counter == 0 { 0 } else { TICKS_PER_WRAP - u64::from(counter) };
                return u64::from(wraps) * TICKS_PER_WRAP + in_period;
            }
        }
    }

    /// Microseconds since [`SysTickClock::start`].
    pub fn now_us(&self) -> u64 {
        self.ticks() / TICKS_PER_US
    }
}

impl tinylidar_runtime::firmware::Clock for SysTickClock {
    fn now_us(&mut self) -> u64 {
        SysTickClock::now_us(self)
    }
}
