//! The deterministic generator the tests share (splitmix64), so that random tests draw the same cases on every
//! run: the unit tests' module, and tests/support's for the integration tests (included by path).

/// splitmix64.
pub struct Rng(pub u64);

// Shared by path with the integration tests: each test uses some of the methods.
#[allow(dead_code)]
impl Rng {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// One of `v`.
    pub fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[(self.next() % v.len() as u64) as usize]
    }

    /// A float in [−1, 1).
    pub fn f(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    }

    /// A double in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// True or false.
    pub fn coin(&mut self) -> bool {
        self.next() & 1 == 0
    }

    /// An integer below `n`.
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}
