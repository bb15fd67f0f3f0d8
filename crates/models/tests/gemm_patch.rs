//! faer's x86 matrix product must be the patched `private-gemm-x86` of
//! `vendor/private-gemm-x86` (its README says what and why): unpatched, every thread that
//! multiplies reserves twice the whole package's L3 times the physical cores as scratch, and a
//! VM that reports a large L3 makes every verb abort under an address-space limit. The limit
//! only bites on such machines, so the patch exports a marker: if the root `Cargo.toml` stops
//! patching the crate, or the patch is replaced by the published source, this test no longer
//! builds.
#![cfg(target_arch = "x86_64")]

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};

/// One test, not two: the harness runs tests on threads of their own, and another test's
/// thread (its stack, its glibc arena) would count in the address space measured below.
#[test]
fn the_matrix_products_assumed_l3_is_capped_and_its_scratch_follows() {
    let [l1, l2, l3] = private_gemm_x86::mouthsync_assumed_cache_bytes();
    assert!(l1 > 0 && l2 >= l1 && l3 >= l2, "cache sizes {l1} {l2} {l3}");
    let cap = private_gemm_x86::MOUTHSYNC_L3_CAP_BYTES.max(4 * l2);
    assert!(
        l3 <= cap,
        "the product assumes an L3 of {l3} bytes, above the patch's cap of {cap}"
    );
    #[cfg(target_os = "linux")]
    a_products_scratch_follows_the_cap();
}

/// The address space a product adds on a fresh thread stays near twice the capped L3 (the
/// scratch), whatever the machine reports; glibc's per-thread arena (64 MiB) and the thread's
/// stack come on top.
#[cfg(target_os = "linux")]
fn a_products_scratch_follows_the_cap() {
    fn vm_size() -> usize {
        let status = std::fs::read_to_string("/proc/self/status").unwrap();
        let line = status.lines().find(|l| l.starts_with("VmSize:")).unwrap();
        let kib: usize = line.split_whitespace().nth(1).unwrap().parse().unwrap();
        kib * 1024
    }
    let n = 384;
    let a = Mat::<f64>::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64);
    let b = Mat::<f64>::from_fn(n, n, |i, j| ((i + 2 * j) % 5) as f64);
    let mut c = Mat::<f64>::zeros(n, n);
    let before = vm_size();
    let grown = std::thread::scope(|s| {
        s.spawn(|| {
            matmul(
                c.as_mut(),
                Accum::Replace,
                a.as_ref(),
                b.as_ref(),
                1.0,
                Par::Seq,
            );
            vm_size().saturating_sub(before)
        })
        .join()
        .unwrap()
    });
    let expected: f64 = (0..n)
        .map(|k| ((3 * 7 + k * 3) % 11) as f64 * ((k + 2 * 5) % 5) as f64)
        .sum();
    assert_eq!(c[(3, 5)], expected);
    let [_, _, l3] = private_gemm_x86::mouthsync_assumed_cache_bytes();
    let allowed = 2 * l3 + (128 << 20);
    assert!(
        grown <= allowed,
        "a product's thread added {grown} bytes of address space (allowed {allowed})"
    );
}
