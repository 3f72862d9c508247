//! The one use of `unsafe` that is not about the C boundary: running a piece of the rasterizer compiled for the
//! CPU features this machine has (AVX2 and FMA on x86-64), detected at run time. It lives here because `unsafe`
//! lives in `ffi/` only.
//!
//! The results are the same either way: Rust's `mul_add` is always fused (without FMA it calls libm's fmaf), and
//! the vector code computes exactly what the scalar code computes, lane by lane. Only the speed differs.

/// Runs `f` compiled with AVX2 and FMA enabled when the CPU has them, else as it is.
#[inline(always)]
pub fn with_best_cpu<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: both features were detected just above, which is what calling a function compiled with them
        // requires.
        return unsafe { avx2_fma(f) };
    }
    f()
}

/// `f`, with AVX2 and FMA instructions allowed (its inlined body is compiled with them).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn avx2_fma<R>(f: impl FnOnce() -> R) -> R {
    f()
}
