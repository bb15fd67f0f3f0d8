//! The process's allocator settings.
//!
//! glibc hands a freed block above its mmap threshold straight back to the kernel, and trims
//! the heap's free top above its trim threshold; both start small and adapt one way only. The
//! analysis frees and reallocates buffers of a few hundred kB to a few MB per block of frames
//! (the network's layer outputs, the GMMs' component scores), so with the defaults each of
//! those pages comes back through a page fault that zeroes it: 13.8 k of the 22.5 k faults of
//! `cues` of a minute, about 8 % of its time (docs/results.md, "Speed (issue 16)"). Fixed
//! thresholds keep freed blocks in the heap for reuse. Peak memory does not grow: what is kept
//! is what the run needed at its peak, and blocks above [`MMAP_THRESHOLD`] still go back at once.

/// Blocks at least this large are mapped on their own and unmapped when freed.
pub const MMAP_THRESHOLD: usize = 4 << 20;
/// Free memory at the top of the heap kept for reuse before it is returned.
pub const TRIM_THRESHOLD: usize = 64 << 20;

/// Sets the thresholds above (glibc on Linux; elsewhere the system allocator is left as it is).
/// Returns whether they were set.
pub fn tune() -> bool {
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
        assert!(tune());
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
