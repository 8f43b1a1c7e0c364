//! Measurement harness for generated solver crates running as Cortex-M
//! firmware under QEMU (or on a real part with a debugger attached).
//!
//! * [`measure`] runs one closure between the [`bench_start`] and
//!   [`bench_stop`] markers (an instruction-count plugin counts what runs
//!   between them) and returns the stack bytes it used, read from a freshly
//!   painted stack.
//! * [`hprintln`] prints over semihosting; [`exit`] ends the run with a
//!   pass/fail status.
//! * The panic handler is chosen by feature: by default it prints the panic
//!   and exits with failure; `panic-never` makes any reachable panic a link
//!   error; `find-panics` spins, so a binary with panic paths still links and
//!   `scripts/find-panics.sh` can name them.
#![no_std]
#![deny(missing_docs)]

use core::ptr::{addr_of, read_volatile, write_volatile};
use core::sync::atomic::{AtomicBool, AtomicU32, Ordering, compiler_fence};
use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_rt::exception;

pub use cortex_m_rt;
pub use cortex_m_semihosting::hprintln;

#[cfg(all(feature = "panic-never", feature = "find-panics"))]
compile_error!("the features `panic-never` and `find-panics` exclude each other");

unsafe extern "C" {
    /// Lowest address of the stack region (end of static RAM), from cortex-m-rt's link.x.
    static _stack_end: u32;
}

/// The word cortex-m-rt's `paint-stack` writes over the whole stack at reset.
const PAINT: u32 = cortex_m_rt::STACK_PAINT_VALUE;

/// Bytes left unpainted below the caller's stack pointer, for the frames of
/// the painting routine itself.
const PAINT_MARGIN: usize = 64;

static MARK: AtomicU32 = AtomicU32::new(0);

/// Start marker of a measured region (its address is handed to the
/// instruction-count plugin).
#[unsafe(no_mangle)]
#[inline(never)]
pub extern "C" fn bench_start() {
    // SAFETY: a volatile store through the atomic's own pointer; volatile
    // so that the call cannot be removed as free of side effects.
    unsafe { write_volatile(MARK.as_ptr(), 1) };
}

/// Stop marker of a measured region. Its body differs from [`bench_start`]
/// so that function merging cannot give both one address.
#[unsafe(no_mangle)]
#[inline(never)]
pub extern "C" fn bench_stop() {
    // SAFETY: as in `bench_start`.
    unsafe { write_volatile(MARK.as_ptr(), 2) };
}

/// Paints `[_stack_end, top)` word by word.
#[inline(never)]
fn paint(top: usize) {
    let mut p = addr_of!(_stack_end) as usize;
    while p < top {
        // SAFETY: the words lie between the end of static RAM and below the
        // live stack (PAINT_MARGIN under the caller's SP), so nothing live is
        // overwritten.
        unsafe { write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
}

/// Address of the lowest word whose paint was scrubbed, scanning up from
/// `_stack_end` to `top`.
#[inline(never)]
fn lowest_used(top: usize) -> usize {
    let mut p = addr_of!(_stack_end) as usize;
    // SAFETY: reads of aligned words inside the stack region.
    while p < top && unsafe { read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    p
}

/// What [`measure`] found besides the closure's result.
#[derive(Clone, Copy, Debug)]
pub struct Usage {
    /// Bytes of stack the closure used below the caller's stack pointer.
    pub bytes: usize,
    /// Bytes of stack there were to use.
    pub available: usize,
    /// True when the lowest stack word was scrubbed: the closure may have run
    /// into static RAM and the count is a lower bound.
    pub exhausted: bool,
    /// SysTick ticks the closure took (0 when [`start_ticks`] was not called).
    pub ticks: u64,
}

/// Calls `f` in a frame of its own, below the stack pointer that
/// [`painted`] reads: code of `f` inlined here uses stack that is counted.
#[inline(never)]
fn run<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// Runs `f` on a freshly painted stack, between the region markers when
/// `marked`.
#[inline(always)]
fn painted<R>(marked: bool, f: impl FnOnce() -> R) -> (R, Usage) {
    let sp = cortex_m::register::msp::read() as usize;
    let top = sp.saturating_sub(PAINT_MARGIN);
    let bottom = addr_of!(_stack_end) as usize;
    paint(top);
    compiler_fence(Ordering::SeqCst);
    let t0 = ticks();
    if marked {
        bench_start();
    }
    let r = core::hint::black_box(run(f));
    if marked {
        bench_stop();
    }
    let t1 = ticks();
    compiler_fence(Ordering::SeqCst);
    let low = lowest_used(top);
    let use_ = Usage {
        bytes: sp.saturating_sub(low),
        available: sp.saturating_sub(bottom),
        exhausted: low <= bottom,
        ticks: t1.saturating_sub(t0),
    };
    (r, use_)
}

/// Runs `f` between the region markers on a freshly painted stack.
#[inline(never)]
pub fn measure<R>(f: impl FnOnce() -> R) -> (R, Usage) {
    painted(true, f)
}

/// Bytes of the buffer [`probe_stack`] puts on the stack.
pub const PROBE_BYTES: usize = 1024;

/// Measures a closure that holds a [`PROBE_BYTES`] buffer on its stack
/// (outside the marked region): a check of the stack measurement itself,
/// which must report at least [`PROBE_BYTES`] plus a small frame. The
/// closure is inlined like a solve is, so the check also covers code
/// inlined into the measured call.
pub fn probe_stack() -> Usage {
    painted(false, || {
        let mut buf = [0u32; PROBE_BYTES / 4];
        core::hint::black_box(&mut buf);
        buf.iter().fold(0, |a, &b| a ^ b)
    })
    .1
}

/// SysTick reload value: the full 24-bit range.
const RELOAD: u32 = 0x00FF_FFFF;

/// SysTick wraps counted by the exception handler.
static WRAPS: AtomicU32 = AtomicU32::new(0);

static TICKING: AtomicBool = AtomicBool::new(false);

#[exception]
fn SysTick() {
    WRAPS.fetch_add(1, Ordering::Relaxed);
}

/// Starts SysTick on the core clock, free running, with one interrupt per
/// wrap so that [`ticks`] spans more than 24 bits. Returns false when the
/// core peripherals were already taken.
///
/// Under QEMU with `-icount shift=6` one instruction is 64 ns of virtual
/// time and the MPS2 boards clock SysTick at 25 MHz, so ticks are 1.6 times
/// the instructions: a count independent of the instruction-count plugin.
pub fn start_ticks() -> bool {
    let Some(mut p) = cortex_m::Peripherals::take() else {
        return false;
    };
    p.SYST.set_clock_source(SystClkSource::Core);
    p.SYST.set_reload(RELOAD);
    p.SYST.clear_current();
    p.SYST.enable_interrupt();
    p.SYST.enable_counter();
    TICKING.store(true, Ordering::SeqCst);
    true
}

/// SysTick ticks since [`start_ticks`] (0 before).
#[inline(never)]
pub fn ticks() -> u64 {
    if !TICKING.load(Ordering::SeqCst) {
        return 0;
    }
    loop {
        let w0 = WRAPS.load(Ordering::SeqCst);
        let current = SYST::get_current();
        let w1 = WRAPS.load(Ordering::SeqCst);
        if w0 == w1 {
            return u64::from(w0) * (u64::from(RELOAD) + 1)
                + u64::from(RELOAD - current.min(RELOAD));
        }
    }
}

/// Prints the measurement lines that follow `end-result` in every case:
/// the solver's storage, the stack used by the measured solve, the probe
/// check of the stack measurement, whether SysTick ran and its ticks, the
/// stack available and whether it was exhausted.
pub fn print_measurements(storage_bytes: usize, ticking: bool, probe: &Usage, stack: &Usage) {
    hprintln!("storage_bytes {}", storage_bytes);
    hprintln!("stack_bytes {}", stack.bytes);
    hprintln!("stack_probe {} {}", PROBE_BYTES, probe.bytes);
    hprintln!("systick {} {}", ticking, stack.ticks);
    hprintln!("stack_available {}", stack.available);
    hprintln!("stack_exhausted {}", stack.exhausted);
}

/// Ends the run: exit status 0 when `ok`, 1 otherwise (QEMU with
/// `-semihosting-config enable=on` turns this into its process status).
pub fn exit(ok: bool) -> ! {
    use cortex_m_semihosting::debug;
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    // Without a debugger the exit call returns: stay here.
    loop {
        cortex_m::asm::wfi();
    }
}

#[cfg(not(any(feature = "panic-never", feature = "find-panics")))]
#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("panicked: {}", info);
    exit(false)
}

#[cfg(feature = "panic-never")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    unsafe extern "Rust" {
        #[link_name = "\n\nERROR(panic-never): a panic is reachable in this firmware; run scripts/find-panics.sh\n\n"]
        fn a_panic_is_reachable() -> !;
    }
    // SAFETY: never runs: the symbol does not exist, so this only links when
    // the optimizer removed every call to the panic handler.
    unsafe { a_panic_is_reachable() }
}

#[cfg(feature = "find-panics")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        cortex_m::asm::nop();
    }
}
