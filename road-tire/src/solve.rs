//! The implicit contact solve of one substep (docs/road.md, "The solve").
//!
//! With the ring's exact propagator the end-of-substep state is affine in the held point forces
//! u, so the tread law of every point is too:
//!
//! ```text
//! force_j = b_j + sum_k M_jk u_k,    depth_j = d_j + sum_k D_jk u_k,
//! u_j = force_j  where depth_j > 0 and force_j > 0,  else u_j = 0.
//! ```
//!
//! An active-set iteration finds the points in contact: solve (I - M_SS) u_S = b_S on the
//! active set S, then move every point whose depth or force has the wrong sign. Nothing is
//! explicit in the tread stiffness, so the solve is stable at any substep and stiffness.

use multiversion::multiversion;

/// Reused storage for [`solve`]: no allocation once sized.
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    active: Vec<bool>,
    next_active: Vec<bool>,
    index: Vec<usize>,
    /// (point, force) of the points with a force.
    pushing: Vec<(usize, f64)>,
    /// The LU factors of the last factored matrix: U in the upper triangle (rows of
    /// [`row_stride`]), and per column the pivot row and the elimination factors of the rows
    /// below, in the order they were applied.
    lu: Vec<f64>,
    pivots: Vec<usize>,
    factors: Vec<f64>,
    /// The active set that `lu` factors I - M_SS of: a solve with it and with none of its
    /// points' maps changed since (a substep like the last) reuses the factors.
    factored_index: Vec<usize>,
    /// The points whose column or row of the maps changed since `lu` was factored.
    changed: Vec<bool>,
    rhs: Vec<f64>,
    /// The forces and depths of every point at the forces of the last check.
    forces: Vec<f64>,
    depths: Vec<f64>,
}

/// What [`solve`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SolveReport {
    /// Active-set iterations (each one dense solve).
    pub iterations: usize,
    /// False if the active set still changed at the last iteration (the last iterate is used,
    /// with negative forces set to zero).
    pub converged: bool,
}

impl Workspace {
    pub fn with_points(k: usize) -> Self {
        Self {
            active: vec![false; k],
            next_active: vec![false; k],
            index: Vec::with_capacity(k),
            pushing: Vec::with_capacity(k),
            lu: vec![0.0; k * row_stride(k)],
            pivots: vec![0; k],
            factors: vec![0.0; k * k],
            factored_index: Vec::with_capacity(k),
            changed: vec![true; k],
            rhs: vec![0.0; k],
            forces: vec![0.0; k],
            depths: vec![0.0; k],
        }
    }

    /// The points in contact after the last solve.
    pub fn active(&self) -> &[bool] {
        &self.active
    }

    /// The depth of every point at the forces of the last solve.
    pub fn depths(&self) -> &[f64] {
        &self.depths
    }

    /// Tells the next solve that the columns and rows of `points` in the maps changed (every
    /// change of the maps must be told: kept factors are reused otherwise).
    pub fn mark_changed(&mut self, points: &[usize]) {
        for &j in points {
            if let Some(changed) = self.changed.get_mut(j) {
                *changed = true;
            }
        }
    }

    /// Puts back the first guess of the next solve, as [`Self::active`] gave it for these
    /// points (the factors kept: they are reused only for the maps they were made of).
    pub fn restore_active(&mut self, active: &[bool]) {
        self.active.copy_from_slice(active);
    }

    /// Sets the first guess of the next solve.
    pub fn set_active(&mut self, active: &[bool]) {
        *self = Self::with_points(active.len());
        self.active.copy_from_slice(active);
    }
}

/// Solves for the held point forces `u` (K) given the affine maps (`b`, `m`) of the forces and
/// (`d`, `dm`) of the depths; `m` and `dm` are K x K, column-major: entry `[j * K + i]` is the
/// force (depth) at i per unit force at j. The active set of the last call is the first guess;
/// changes of the maps since the last call are told by [`Workspace::mark_changed`].
pub fn solve(b: &[f64], m: &[f64], d: &[f64], dm: &[f64], work: &mut Workspace, u: &mut [f64]) -> SolveReport {
    let k = b.len();
    if work.active.len() != k {
        *work = Workspace::with_points(k);
    }
    // A point is a candidate when, with the others as they were, it would push.
    let max_iterations = 2 * k + 4;
    let mut report = SolveReport { iterations: 0, converged: false };
    for iteration in 0..max_iterations {
        report.iterations = iteration + 1;
        solve_active(b, m, work, u);
        // The points that push (u is zero off the active set).
        work.pushing.clear();
        work.pushing.extend(work.index.iter().map(|&i| (i, u[i])).filter(|&(_, ui)| ui != 0.0));
        check(b, m, d, dm, work);
        let mut changed = false;
        for ((next, &active), (&force, &depth)) in
            work.next_active.iter_mut().zip(&work.active).zip(work.forces.iter().zip(&work.depths))
        {
            *next = depth > 0.0 && force > 0.0;
            changed |= *next != active;
        }
        if !changed {
            report.converged = true;
            return report;
        }
        std::mem::swap(&mut work.active, &mut work.next_active);
    }
    for ui in u.iter_mut() {
        *ui = ui.max(0.0);
    }
    work.pushing.clear();
    work.pushing.extend(u.iter().copied().enumerate().filter(|&(_, ui)| ui != 0.0));
    check(b, m, d, dm, work);
    report
}

/// The forces and depths of all points at the forces of `work.pushing` (the others zero), one
/// column of the maps per pushing point.
fn check(b: &[f64], m: &[f64], d: &[f64], dm: &[f64], work: &mut Workspace) {
    work.forces.copy_from_slice(b);
    work.depths.copy_from_slice(d);
    add_columns(&work.pushing, m, &mut work.forces);
    add_columns(&work.pushing, dm, &mut work.depths);
}

/// sum += m_i u_i over the (i, u_i) of `terms`, m_i column i of the column-major `m`, in that
/// order (the dense loops here are compiled for AVX2 too, chosen at run time like the ring's
/// kernel; without fused multiply-adds, so both give the same bits).
#[multiversion(targets("x86_64+avx+avx2"), dispatcher = "indirect")]
fn add_columns(terms: &[(usize, f64)], m: &[f64], sum: &mut [f64]) {
    let k = sum.len();
    for &(i, ui) in terms {
        let column = &m[i * k..(i + 1) * k];
        // Four at a time, then the rest (fewer loop overheads than the compiler's own split).
        let (whole, rest) = sum.split_at_mut(k - k % VECTOR);
        for (s, mi) in whole.chunks_exact_mut(VECTOR).zip(column.chunks_exact(VECTOR)) {
            for (s, mi) in s.iter_mut().zip(mi) {
                *s += mi * ui;
            }
        }
        for (s, mi) in rest.iter_mut().zip(&column[k - k % VECTOR..]) {
            *s += mi * ui;
        }
    }
}

/// u_S = (I - M_SS)^-1 b_S on the active set, u = 0 elsewhere (LU with partial pivoting). The
/// factors of the last call are reused when the active set is the one it factored and none of
/// its points' maps changed since.
fn solve_active(b: &[f64], m: &[f64], work: &mut Workspace, u: &mut [f64]) {
    let k = b.len();
    work.index.clear();
    work.index.extend((0..k).filter(|&j| work.active[j]));
    u.fill(0.0);
    let s = work.index.len();
    if s == 0 {
        return;
    }
    // Entry (r, c) of I - M_SS: M at (index[r], index[c]), column-major.
    let index = &work.index;
    let same = work.factored_index == *index && !index.iter().any(|&j| work.changed[j]);
    if !same {
        let stride = row_stride(s);
        let matrix = &mut work.lu[..s * stride];
        for (c, &jc) in index.iter().enumerate() {
            let column = &m[jc * k..(jc + 1) * k];
            for (r, &jr) in index.iter().enumerate() {
                matrix[r * stride + c] = -column[jr];
            }
            matrix[c * stride + c] += 1.0;
        }
        for row in matrix.chunks_exact_mut(stride) {
            row[s..].fill(0.0);
        }
        factor(matrix, &mut work.pivots[..s], &mut work.factors[..s * s], s);
        work.factored_index.clone_from(&work.index);
        work.changed.fill(false);
    }
    let x = &mut work.rhs[..s];
    for (x, &j) in x.iter_mut().zip(&work.index) {
        *x = b[j];
    }
    substitute(&work.lu[..s * row_stride(s)], &work.pivots[..s], &work.factors[..s * s], x);
    for (&x, &j) in x.iter().zip(&work.index) {
        u[j] = x;
    }
}

/// Solves with the factors of [`factor`]: its row swaps and eliminations, in its order, on the
/// right-hand side `x`, then back substitution with U.
#[multiversion(targets("x86_64+avx+avx2"), dispatcher = "indirect")]
fn substitute(a: &[f64], pivots: &[usize], factors: &[f64], x: &mut [f64]) {
    let (s, stride) = (x.len(), row_stride(x.len()));
    for (col, &pivot) in pivots.iter().enumerate() {
        x.swap(col, pivot);
        let (done, rest) = x.split_at_mut(col + 1);
        let pivot_value = done[col];
        for (x, factor) in rest.iter_mut().zip(&factors[col * s + col + 1..(col + 1) * s]) {
            *x -= factor * pivot_value;
        }
    }
    for r in (0..s).rev() {
        let row = &a[r * stride..r * stride + s];
        let mut sum = x[r];
        for (a, x) in row[r + 1..].iter().zip(&x[r + 1..]) {
            sum -= a * x;
        }
        x[r] = if row[r] == 0.0 { 0.0 } else { sum / row[r] };
    }
}

/// The row stride of the factored s x s matrix: s rounded up to whole vectors of [`VECTOR`],
/// the padding zero, so that the eliminations run over whole vectors.
fn row_stride(s: usize) -> usize {
    s.next_multiple_of(VECTOR)
}

const VECTOR: usize = 4;

/// Gaussian elimination with partial pivoting of the s x s `a` (rows of [`row_stride`]) in place
/// (U left in its upper triangle), recording per column the pivot row (the last of the largest
/// magnitude) and the factors of the rows below (zero where the column has nothing to
/// eliminate). A row's update starts at the vector that holds the column: the entries left of
/// it are below the diagonal, never read again.
#[multiversion(targets("x86_64+avx+avx2"), dispatcher = "indirect")]
fn factor(a: &mut [f64], pivots: &mut [usize], factors: &mut [f64], s: usize) {
    let stride = row_stride(s);
    for col in 0..s {
        let (mut pivot, mut largest) = (col, a[col * stride + col].abs());
        for p in col + 1..s {
            let magnitude = a[p * stride + col].abs();
            if magnitude >= largest {
                (pivot, largest) = (p, magnitude);
            }
        }
        pivots[col] = pivot;
        if pivot != col {
            let (upper, lower) = a.split_at_mut(pivot * stride);
            upper[col * stride..(col + 1) * stride].swap_with_slice(&mut lower[..stride]);
        }
        let (upper, lower) = a.split_at_mut((col + 1) * stride);
        let start = col - col % VECTOR;
        let pivot_row = &upper[col * stride + start..(col + 1) * stride];
        let diagonal = upper[col * stride + col];
        for (row, factor) in lower.chunks_exact_mut(stride).zip(&mut factors[col * s + col + 1..(col + 1) * s]) {
            let f = if diagonal == 0.0 { 0.0 } else { row[col] / diagonal };
            *factor = f;
            if f != 0.0 {
                for (x, p) in row[start..].iter_mut().zip(pivot_row) {
                    *x -= f * p;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn independent_points_are_clamped_springs() {
        // Two decoupled points: u = b / (1 - m) where it pushes, 0 where the depth is negative.
        let (b, m) = ([10.0, 5.0, -1.0], [-4.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]);
        let (d, dm) = ([0.01, -0.02, 0.01], [0.0; 9]);
        let mut work = Workspace::default();
        let mut u = [0.0; 3];
        let report = solve(&b, &m, &d, &dm, &mut work, &mut u);
        assert!(report.converged);
        assert_eq!(u, [2.0, 0.0, 0.0]);
        assert_eq!(work.active(), &[true, false, false]);
    }

    #[test]
    fn kept_factors_give_the_fresh_solution_bit_for_bit() {
        // Three coupled points all pushing: a second solve with the same maps reuses the
        // factors, one with a changed map entry (marked) factors again; both equal a fresh
        // workspace's.
        let mut m = [-1.0, -0.3, -0.1, -0.3, -1.2, -0.2, -0.1, -0.2, -0.9];
        let (d, dm) = ([0.01; 3], [0.0; 9]);
        let fresh = |b: &[f64], m: &[f64]| {
            let mut u = [0.0; 3];
            solve(b, m, &d, &dm, &mut Workspace::default(), &mut u);
            u
        };
        let mut work = Workspace::default();
        let mut u = [0.0; 3];
        for (b, change) in [([50.0, 40.0, 30.0], 0.0), ([20.0, 45.0, 35.0], 0.0), ([20.0, 45.0, 35.0], -0.05)] {
            m[1] += change;
            if change != 0.0 {
                work.mark_changed(&[0, 1]);
            }
            solve(&b, &m, &d, &dm, &mut work, &mut u);
            assert_eq!(u.map(f64::to_bits), fresh(&b, &m).map(f64::to_bits), "{b:?}");
            assert!(u.iter().all(|&x| x > 0.0));
        }
    }

    #[test]
    fn coupled_points_match_the_dense_solution_and_release_a_lifted_point() {
        // Point 1 pushes alone, but point 0's load lifts it off (a negative coupling in depth;
        // column-major: the depths per unit force at 0, then at 1).
        let b = [100.0, 1.0];
        let m = [-1.0, -0.5, -0.5, -1.0];
        let d = [0.01, 0.001];
        let dm = [-1e-4, -1e-4, 0.0, -1e-4];
        let mut work = Workspace::default();
        let mut u = [0.0; 2];
        let report = solve(&b, &m, &d, &dm, &mut work, &mut u);
        assert!(report.converged);
        // Point 0 alone: u0 = 100 / 2 = 50; point 1 then has depth 0.001 - 50e-4 < 0.
        assert_eq!(u, [50.0, 0.0]);
        // Both active would give u = (I - M)^-1 b; check the solver on a case where both push.
        let b = [100.0, 80.0];
        let mut u = [0.0; 2];
        solve(&b, &m, &d, &[0.0; 4], &mut work, &mut u);
        // (I - M) = [[2, .5], [.5, 2]]: det 3.75.
        let exact = [(2.0 * 100.0 - 0.5 * 80.0) / 3.75, (2.0 * 80.0 - 0.5 * 100.0) / 3.75];
        assert!((u[0] - exact[0]).abs() < 1e-12 && (u[1] - exact[1]).abs() < 1e-12, "{u:?}");
    }
}
