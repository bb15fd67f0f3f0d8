//! The process's allocator settings.
//!
//! glibc hands a freed block above its mmap threshold straight back to the kernel, and trims
//! the heap's free top above its trim threshold; both start small and adapt one way only. The
//! analysis frees and reallocates buffers of a few hundred kB to a few MB per block of frames
//! (the network's layer outputs, the GMMs' component scores), so with the defaults each of
//! those pages comes back through a page fault that zeroes it: 13.8 k of the 22.5 k faults of
//! `cues` of a minute, about 8 % of its time (docs/results.md, "How the speed was reached (issue 16)"). Fixed
//! thresholds keep freed blocks in the heap for reuse. Peak memory does not grow: what is kept
//! is what the run needed at its peak, and blocks above [`MMAP_THRESHOLD`] still go back at once.
//!
//! What remains are first touches: every fresh 4 kB page costs a fault (about a microsecond on
//! this project's virtual machines), 11 k of them for a 3 s line, 6 % of its time. The kernel
//! backs a region with 2 MB pages, one fault each, where the process asks for it
//! (`MADV_HUGEPAGE`; the kernel's default `madvise` mode), which glibc does for its heap only
//! when told by an environment variable (`glibc.malloc.hugetlb`) at start. So the heap is grown
//! once by [`HUGE_HEAP`] at start and that range marked, and all threads allocate from it (one
//! arena; small blocks still come from each thread's own cache without a lock). Nothing is
//! touched in advance: a page counts towards resident memory once used, as before, in 2 MB
//! steps.

/// Blocks at least this large are mapped on their own and unmapped when freed.
pub const MMAP_THRESHOLD: usize = 4 << 20;
/// Free memory at the top of the heap kept for reuse before it is returned.
pub const TRIM_THRESHOLD: usize = 64 << 20;
/// The heap reserved at start for transparent huge pages.
pub const HUGE_HEAP: usize = 64 << 20;
/// The size of a transparent huge page on x86-64.
const HUGE_PAGE: usize = 2 << 20;

/// Sets the thresholds above and reserves the huge-page heap (glibc on Linux; elsewhere the
/// system allocator is left as it is): the first thing `main` does, before any other thread.
/// Returns whether the thresholds were set; the huge pages are a request the kernel may decline
/// (`tests/memory.rs` counts the faults of a run).
pub fn tune() -> bool {
    let set = set_thresholds();
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    reserve_huge_heap();
    set
}

/// Sets [`MMAP_THRESHOLD`] and [`TRIM_THRESHOLD`]; returns whether both were taken.
fn set_thresholds() -> bool {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        // SAFETY: `mallopt` only changes the allocator's parameters, under the allocator's own
        // lock, and both values are within glibc's accepted ranges (the mmap threshold at most
        // 32 MiB on 64-bit, the trim threshold any size).
        let mmap = unsafe { libc::mallopt(libc::M_MMAP_THRESHOLD, MMAP_THRESHOLD as libc::c_int) };
        let trim = unsafe { libc::mallopt(libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD as libc::c_int) };
        mmap == 1 && trim == 1
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    {
        false
    }
}

/// Grows the main heap by [`HUGE_HEAP`] and marks the whole 2 MB pages of the growth for
/// transparent huge pages; returns the marked range's length (0 if nothing was marked).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn reserve_huge_heap() -> usize {
    // SAFETY: the calls only change the allocator's parameters and the kernel's advice for
    // pages of the heap that glibc has mapped (between the break before and after the growth);
    // `sbrk(0)` only reads the break; the block is freed at once and never read or written.
    unsafe {
        libc::mallopt(libc::M_ARENA_MAX, 1);
        libc::mallopt(libc::M_TOP_PAD, HUGE_HEAP as libc::c_int);
        let before = libc::sbrk(0) as usize;
        // Below the mmap threshold, so served by the heap, which grows by it and the pad
        // unless its free top already holds it.
        // (`black_box`: an unused allocation and its free may be removed by the optimiser.)
        let block = std::hint::black_box(libc::malloc(MMAP_THRESHOLD - 4096));
        libc::free(block);
        let after = libc::sbrk(0) as usize;
        // Later growth in glibc's usual steps.
        libc::mallopt(libc::M_TOP_PAD, 128 << 10);
        let start = before.next_multiple_of(HUGE_PAGE);
        let end = after & !(HUGE_PAGE - 1);
        if end <= start || before == usize::MAX || after == usize::MAX {
            return 0;
        }
        let advised = libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
        if advised == 0 {
            end - start
        } else {
            0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On glibc both settings are accepted; a large freed block is then reused rather than
    /// returned, which the page-fault count of the running process shows.
    #[test]
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    fn freed_blocks_are_reused_without_new_faults() {
        fn minor_faults() -> i64 {
            // SAFETY: `getrusage` fills the struct it is given.
            let mut u: libc::rusage = unsafe { std::mem::zeroed() };
            assert_eq!(unsafe { libc::getrusage(libc::RUSAGE_THREAD, &mut u) }, 0);
            u.ru_minflt
        }
        // The thresholds alone: the huge-page heap is one arena for all threads, which in a
        // test process would be shared with the other tests' threads running beside this one.
        assert!(set_thresholds());
        // Below the mmap threshold, above glibc's initial 128 kB one.
        let size = 2 << 20;
        let touch = || {
            let v = std::hint::black_box(vec![1u8; size]);
            v.iter().step_by(4096).map(|&b| b as usize).sum::<usize>()
        };
        touch();
        let before = minor_faults();
        for _ in 0..20 {
            assert_eq!(touch(), size / 4096);
        }
        let faults = minor_faults() - before;
        // With glibc's own thresholds the freed block goes back to the kernel and its 512 pages
        // fault in again.
        assert!(
            faults < 100,
            "{faults} page faults for 20 reused 2 MB blocks"
        );
    }
}
