//! Which vector extensions the running CPU has, asked in one place for every crate with a
//! vector kernel (this one, the models, the recogniser, the renderer, the face). Each kernel
//! compiled for an extension is called only behind these, and keeps a scalar twin that its
//! tests hold it to bit for bit. std caches the CPUID answer: a call is a load and a test.
//!
//! ```
//! // A machine with AVX2 and FMA has AVX.
//! assert!(!mouthsync_hmm::simd::avx2_fma() || mouthsync_hmm::simd::avx());
//! ```

/// AVX (256-bit floating point).
#[inline]
pub fn avx() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// SSSE3 (128-bit byte shuffles).
#[inline]
pub fn ssse3() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("ssse3");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// AVX2 (256-bit integer and float lanes, gathers, permutes).
#[inline]
pub fn avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// AVX2 with fused multiply-add.
#[inline]
pub fn avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    return avx2() && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    false
}
