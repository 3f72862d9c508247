//! Knot vectors, B-spline evaluation (de Boor), and the conversion of a B-spline span into its Bézier piece
//! (blossoming: the Bézier points of the span [a, b] are the blossom values f(a, …, a, b, …, b)), with the
//! Bézier evaluation (Bernstein basis and its derivative) the tessellation uses. All in f64 on homogeneous
//! coordinates: a rational map's control points are (w·x, w·y, …, w), divided only when a point is output.

// Index loops over control nets and coordinates read as the formulas do.
#![allow(clippy::needless_range_loop)]

/// GLU's MAXORDER: orders above it are GLU_NURBS_ERROR1.
pub const MAX_ORDER: usize = 24;
/// Knots closer than this are one knot for the "valid knot range is empty" check (GLU's knotvector TOLERANCE).
const KNOT_TOLERANCE: f64 = 1.0e-5;

/// A validated knot vector with its order: `knots.len() - order` control points.
#[derive(Clone, Debug, PartialEq)]
pub struct KnotVector {
    /// The knots, nondecreasing.
    pub knots: Vec<f64>,
    /// The order (degree + 1), 1..=24.
    pub order: usize,
}

/// GLU's knot-vector checks (its `Knotvector::validate`), in its order: the GLU_NURBS_ERRORn number (1 order
/// unsupported, 2 too few knots, 3 empty valid range, 4 decreasing, 5 multiplicity above the order).
pub fn validate(knots: &[f64], order: i64) -> Result<(), u32> {
    if order < 1 || order > MAX_ORDER as i64 {
        return Err(1);
    }
    let order = order as usize;
    if knots.len() < 2 * order {
        return Err(2);
    }
    let last = knots.len() - 1;
    if knots[last - (order - 1)] - knots[order - 1] < KNOT_TOLERANCE {
        return Err(3);
    }
    if knots.windows(2).any(|w| w[0] > w[1]) {
        return Err(4);
    }
    let mut j = 0;
    while j < last {
        let mut multi = 1;
        while j < last && knots[j] == knots[j + 1] {
            multi += 1;
            j += 1;
        }
        if multi > order {
            return Err(5);
        }
        j += 1;
    }
    // NaN knots pass the comparisons above as GLU's do; they are refused here, since no span could be found.
    if knots.iter().any(|k| !k.is_finite()) {
        return Err(3);
    }
    Ok(())
}

impl KnotVector {
    /// The number of control points.
    pub fn count(&self) -> usize {
        self.knots.len() - self.order
    }

    /// The valid parameter range [t_{k-1}, t_{n}] (n = the number of control points).
    pub fn range(&self) -> (f64, f64) {
        (self.knots[self.order - 1], self.knots[self.count()])
    }

    /// The spans of the valid range: (index i of the span [t_i, t_{i+1}), its ends), empty spans skipped.
    pub fn spans(&self) -> Vec<(usize, f64, f64)> {
        (self.order - 1..self.count())
            .filter(|&i| self.knots[i] < self.knots[i + 1])
            .map(|i| (i, self.knots[i], self.knots[i + 1]))
            .collect()
    }

    /// The span index whose [t_i, t_{i+1}) holds `t` (clamped to the valid range; the last span for its end).
    pub fn find_span(&self, t: f64) -> usize {
        let spans = self.spans();
        for &(i, _, b) in &spans {
            if t < b {
                return i;
            }
        }
        spans.last().map_or(self.order - 1, |s| s.0)
    }

    /// The blossom of the degree-(k−1) piece on span `i` at the arguments `args` (k−1 of them), by de Boor's
    /// algorithm with a different parameter at each level. `ctrl(j)` gives control point j (of `dim` values).
    fn blossom(&self, i: usize, args: &[f64], dim: usize, ctrl: &dyn Fn(usize) -> [f64; 4]) -> [f64; 4] {
        let p = self.order - 1;
        let mut d: Vec<[f64; 4]> = (0..=p).map(|j| ctrl(i + j - p)).collect();
        for (r, &x) in args.iter().enumerate() {
            let r = r + 1;
            for j in (r..=p).rev() {
                let idx = i + j - p;
                let lo = self.knots[idx];
                let hi = self.knots[idx + p + 1 - r];
                let a = if hi > lo { (x - lo) / (hi - lo) } else { 0.0 };
                for c in 0..dim {
                    d[j][c] = (1.0 - a) * d[j - 1][c] + a * d[j][c];
                }
            }
        }
        d[p]
    }

    /// The value at `t` of the spline with control points `ctrl` (de Boor's algorithm on the span of `t`).
    pub fn eval(&self, t: f64, dim: usize, ctrl: &dyn Fn(usize) -> [f64; 4]) -> [f64; 4] {
        let args = vec![t; self.order - 1];
        self.blossom(self.find_span(t), &args, dim, ctrl)
    }

    /// The k Bézier control points of span `i` ([t_i, t_{i+1}]).
    pub fn bezier(&self, i: usize, dim: usize, ctrl: &dyn Fn(usize) -> [f64; 4]) -> Vec<[f64; 4]> {
        let p = self.order - 1;
        let (a, b) = (self.knots[i], self.knots[i + 1]);
        (0..=p)
            .map(|j| {
                let mut args = vec![a; p - j];
                args.extend(std::iter::repeat_n(b, j));
                self.blossom(i, &args, dim, ctrl)
            })
            .collect()
    }
}

/// The Bernstein basis of degree `n` at `s` and its derivative (d/ds), into `b` and `db` (n + 1 values each).
pub fn bernstein(n: usize, s: f64, b: &mut [f64], db: &mut [f64]) {
    // Degree n − 1 first (for the derivative), then one more step.
    b[0] = 1.0;
    for k in 1..n {
        let mut saved = 0.0;
        for j in 0..k {
            let t = b[j];
            b[j] = saved + (1.0 - s) * t;
            saved = s * t;
        }
        b[k] = saved;
    }
    if n == 0 {
        db[0] = 0.0;
        return;
    }
    // d/ds B_{j,n} = n (B_{j-1,n-1} − B_{j,n-1}).
    for j in 0..=n {
        let lo = if j > 0 { b[j - 1] } else { 0.0 };
        let hi = if j < n { b[j] } else { 0.0 };
        db[j] = n as f64 * (lo - hi);
    }
    let mut saved = 0.0;
    for j in 0..n {
        let t = b[j];
        b[j] = saved + (1.0 - s) * t;
        saved = s * t;
    }
    b[n] = saved;
}

/// A Bézier patch: `ou` × `ov` control points of `dim` homogeneous values, point (i, j) at `pts[i * ov + j]`.
#[derive(Clone, Debug)]
pub struct BezierPatch {
    /// Order in u.
    pub ou: usize,
    /// Order in v.
    pub ov: usize,
    /// Control points.
    pub pts: Vec<[f64; 4]>,
}

impl BezierPatch {
    /// The point and its partial derivatives (homogeneous, `dim` values) at local (s, t) in [0, 1]².
    pub fn eval(&self, s: f64, t: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let mut bu = [0.0; MAX_ORDER];
        let mut dbu = [0.0; MAX_ORDER];
        let mut bv = [0.0; MAX_ORDER];
        let mut dbv = [0.0; MAX_ORDER];
        bernstein(self.ou - 1, s, &mut bu, &mut dbu);
        bernstein(self.ov - 1, t, &mut bv, &mut dbv);
        let (mut p, mut pu, mut pv) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        for i in 0..self.ou {
            for j in 0..self.ov {
                let c = &self.pts[i * self.ov + j];
                let (w, wu, wv) = (bu[i] * bv[j], dbu[i] * bv[j], bu[i] * dbv[j]);
                for k in 0..4 {
                    p[k] += w * c[k];
                    pu[k] += wu * c[k];
                    pv[k] += wv * c[k];
                }
            }
        }
        (p, pu, pv)
    }
}

/// A Bézier curve segment: `order` control points of homogeneous values.
#[derive(Clone, Debug)]
pub struct BezierCurve {
    /// Control points.
    pub pts: Vec<[f64; 4]>,
}

impl BezierCurve {
    /// The point at local s in [0, 1].
    pub fn eval(&self, s: f64) -> [f64; 4] {
        let n = self.pts.len() - 1;
        let mut b = [0.0; MAX_ORDER];
        let mut db = [0.0; MAX_ORDER];
        bernstein(n, s, &mut b, &mut db);
        let mut p = [0.0; 4];
        for (i, c) in self.pts.iter().enumerate() {
            for k in 0..4 {
                p[k] += b[i] * c[k];
            }
        }
        p
    }

    /// de Casteljau subdivision at local s: the two halves.
    pub fn split(&self, s: f64) -> (BezierCurve, BezierCurve) {
        let n = self.pts.len();
        let mut work = self.pts.clone();
        let mut left = Vec::with_capacity(n);
        let mut right = vec![[0.0; 4]; n];
        for r in 0..n {
            left.push(work[0]);
            right[n - 1 - r] = work[n - 1 - r];
            for j in 0..n - 1 - r {
                for k in 0..4 {
                    work[j][k] = (1.0 - s) * work[j][k] + s * work[j + 1][k];
                }
            }
        }
        (BezierCurve { pts: left }, BezierCurve { pts: right })
    }
}
