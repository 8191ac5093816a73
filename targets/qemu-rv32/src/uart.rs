//! The `virt` machine's UART: an NS16550A at 0x1000_0000 with byte-wide registers (QEMU:
//! hw/char/serial.c), which QEMU connects to its first `-serial` / `-chardev` backend.
//!
//! The FIFOs stay off, as after reset: turning them on flushes the receiver (on a real 16550 and in
//! QEMU), which would drop a byte the host sent before the firmware started. So the UART holds one
//! received byte, and QEMU offers the host's next byte only once the guest has read it: nothing is
//! lost however slowly the firmware reads; the rest waits in QEMU's socket or pipe. No interrupts:
//! the firmware polls the line status register.
//!
//! Register access is the only `unsafe` in the firmware: volatile reads and writes of the UART's
//! memory-mapped registers, at addresses fixed by the board.

use core::convert::Infallible;
use core::ptr;

/// Base address of the UART on `virt`.
const UART_BASE: usize = 0x1000_0000;
/// Register offsets (16550; registers 0 and 1 are the divisor latch while LCR's DLAB is set).
const RBR_THR: usize = 0;
const IER: usize = 1;
const LCR: usize = 3;
const LSR: usize = 5;
const DLL: usize = 0;
const DLM: usize = 1;
/// LCR: 8 data bits, no parity, one stop bit; DLAB selects the divisor latch.
const LCR_8N1: u8 = 0b0000_0011;
const LCR_DLAB: u8 = 1 << 7;
/// LSR: a received byte waits / the transmit holding register is free / the transmitter is idle.
const LSR_DATA_READY: u8 = 1 << 0;
const LSR_THR_EMPTY: u8 = 1 << 5;
const LSR_TX_IDLE: u8 = 1 << 6;
/// The UART's input clock on `virt` (the device tree's `clock-frequency`) and the line rate the
/// divisor is set for. QEMU moves bytes at the backend's pace whatever the rate; real hardware
/// would not.
const UART_CLOCK_HZ: u32 = 3_686_400;
pub const BAUD: u32 = 115_200;
const DIVISOR: u32 = UART_CLOCK_HZ / (16 * BAUD);
const _: () = assert!(DIVISOR >= 1 && DIVISOR <= 0xFFFF, "the divisor latch is 16 bits, and 0 stops the UART");

/// The UART, configured for both directions. Owning one is owning the peripheral: [`Uart::take`]
/// hands it out once.
pub struct Uart {
    _owned: (),
}

/// Whether [`Uart::take`] has handed out the UART (single hart, no interrupts use it).
static TAKEN: core::sync::atomic::AtomicBool = core::sync::atomic::AtomicBool::new(false);

impl Uart {
    /// The UART, configured; `None` if it was taken before.
    pub fn take() -> Option<Self> {
        // Load then store (RV32IMC has no atomic swap); nothing else runs while main starts.
        if TAKEN.load(core::sync::atomic::Ordering::Relaxed) {
            return None;
        }
        TAKEN.store(true, core::sync::atomic::Ordering::Relaxed);
        write_register(IER, 0);
        write_register(LCR, LCR_DLAB);
        write_register(DLL, DIVISOR as u8);
        write_register(DLM, (DIVISOR >> 8) as u8);
        write_register(LCR, LCR_8N1);
        Some(Uart { _owned: () })
    }

    /// The received byte, if one is waiting.
    pub fn try_read_byte(&mut self) -> Option<u8> {
        if read_register(LSR) & LSR_DATA_READY == 0 {
            return None;
        }
        Some(read_register(RBR_THR))
    }

    /// Waits for the next received byte.
    pub fn read_byte(&mut self) -> u8 {
        loop {
            if let Some(byte) = self.try_read_byte() {
                return byte;
            }
        }
    }

    /// Fills `buf` with the next received bytes.
    pub fn read_bytes(&mut self, buf: &mut [u8]) {
        buf.iter_mut().for_each(|slot| *slot = self.read_byte());
    }

    /// Sends `bytes`.
    pub fn write_bytes(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&byte| self.write_byte(byte));
    }

    /// Sends one byte, waiting while the transmit holding register is full.
    pub fn write_byte(&mut self, byte: u8) {
        while read_register(LSR) & LSR_THR_EMPTY == 0 {}
        write_register(RBR_THR, byte);
    }
}

fn read_register(offset: usize) -> u8 {
    // SAFETY: UART_BASE + offset is one of the UART's byte registers (offsets above), always mapped
    // on this board; reading RBR takes the received byte, which is what the callers want.
    unsafe { ptr::read_volatile((UART_BASE + offset) as *const u8) }
}

fn write_register(offset: usize, value: u8) {
    // SAFETY: as in `read_register`; the values written are the documented ones for the register.
    unsafe { ptr::write_volatile((UART_BASE + offset) as *mut u8, value) }
}

impl embedded_io::ErrorType for Uart {
    type Error = Infallible;
}

impl embedded_io::Read for Uart {
    /// Waits for at least one byte, then returns what has arrived without waiting again.
    fn read(&mut self, buf: &mut [u8]) -> Result<usize, Infallible> {
        let Some((first, rest)) = buf.split_first_mut() else { return Ok(0) };
        *first = self.read_byte();
        let mut count = 1;
        for slot in rest {
            match self.try_read_byte() {
                Some(byte) => *slot = byte,
                None => break,
            }
            count += 1;
        }
        Ok(count)
    }
}

impl embedded_io::ReadReady for Uart {
    fn read_ready(&mut self) -> Result<bool, Infallible> {
        Ok(read_register(LSR) & LSR_DATA_READY != 0)
    }
}

impl embedded_io::Write for Uart {
    fn write(&mut self, buf: &[u8]) -> Result<usize, Infallible> {
        self.write_bytes(buf);
        Ok(buf.len())
    }

    /// Overridden because the provided `write_all` panics if `write` returns `Ok(0)` (which this
    /// one never does), and that panic path would fail the release link (tinylidar-panic-never).
    fn write_all(&mut self, buf: &[u8]) -> Result<(), Infallible> {
        self.write_bytes(buf);
        Ok(())
    }

    /// Waits until the last byte has left the transmitter.
    fn flush(&mut self) -> Result<(), Infallible> {
        while read_register(LSR) & LSR_TX_IDLE == 0 {}
        Ok(())
    }
}
