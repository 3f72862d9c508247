//! SIMD dispatch: running a piece of the pipeline compiled for the CPU features this machine has (AVX2 and FMA on
//! x86-64), detected at run time. This is the one use of `unsafe` outside the C boundary (`ffi/`): a call into a
//! function compiled with target features the caller has checked for.
//!
//! The results are the same either way: Rust's `mul_add` is always fused (without FMA it calls a software fmaf),
//! and the vector code computes exactly what the scalar code computes, lane by lane. Only the speed differs.
//!
//! The work is a `Kernel` rather than a closure because a closure's body is a function of its own, which LLVM
//! may decline to inline into the feature-enabled wrapper: then it runs without AVX2, with a library call per
//! fused multiply-add (4× slower, seen in practice). `Kernel::run` is `#[inline(always)]`, so its body is always
//! compiled inside the wrapper, with the features.

#![allow(unsafe_code)]

/// A piece of work to run with the best instructions the CPU has. Implementations must mark `run`
/// `#[inline(always)]` (that is what puts its body inside the feature-enabled wrapper).
pub trait Kernel {
    /// What the work returns.
    type Output;
    /// Does the work.
    fn run(self) -> Self::Output;
}

/// Runs `k` compiled with AVX2 and FMA enabled when the CPU has them, else as it is.
#[inline(always)]
pub fn with_best_cpu<K: Kernel>(k: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: both features were detected just above, which is what calling a function compiled with them
        // requires.
        return unsafe { avx2_fma(k) };
    }
    k.run()
}

/// `k.run()`, with AVX2 and FMA instructions allowed (its inlined body is compiled with them).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn avx2_fma<K: Kernel>(k: K) -> K::Output {
    k.run()
}
