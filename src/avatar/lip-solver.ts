// Retargeting by measurement: per frame, the morph-target weights in [0, 1] whose measured lip-point motions best reproduce the lip-point targets (bounded, regularised least squares, warm-started).

/**
 * The problem, in the units of the targets (data-face mm):
 *
 *   minimise  Σ_r c_r (A_r · w − t_r)²  +  λ |w − w_prev|²  +  μ |w|²   subject to 0 ≤ w_k ≤ 1,
 *
 * with A (m rows × n controls) what each control does to each measured lip coordinate, c the rows'
 * importance, w_prev the last frame's solution (λ keeps weights from flickering between near-equivalent
 * shapes; μ prefers the smallest set of shapes). It is a box-constrained convex quadratic program,
 * solved exactly by a primal active-set method on the normal equations H w = g (H = AᵀCA + (λ+μ)I,
 * g = AᵀCt + λ w_prev): the weights strictly inside (0, 1) are solved for together (a Cholesky
 * factorisation of their block of H), the others held at their bound; a step that would leave the box
 * stops at the first bound and fixes that weight; a bound weight whose gradient points into the box is
 * freed. Started from the last frame's weights and their free set, whose factor it keeps (a freed weight
 * adds a row to it, a weight that hits a bound leaves by a rank-one update, both O(|F|²); it is factorised
 * anew only when the row-weight set changes), a frame usually costs a pair of triangular solves.
 */
export interface LipSolverOptions {
  /** λ, mm² per unit weight change between frames (default 0.4). */
  smoothing?: number;
  /** μ, mm² per unit weight (default 0.5: a shape at full weight costs what a 0.7 mm miss does). */
  damping?: number;
}

export interface LipSolver {
  /** Number of controls (unknowns) and of measured rows. */
  readonly n: number;
  readonly m: number;
  /** The current weights (the last solution; the next frame's warm start). Do not write. */
  readonly weights: Float64Array;
  /** Active-set iterations (factorisations) the last solve took. */
  readonly sweeps: number;
  /** Solves one frame for the targets `t` (length m) with row weights `set` (an index into the sets given) and returns `weights`. No allocation. */
  solve(t: ArrayLike<number>, set?: number): Float64Array;
  /** Writes A·w (what the current weights do to each row) into `out` (length m). */
  predict(out: Float64Array): Float64Array;
  /** Back to all weights 0. */
  reset(): void;
}

/**
 * `a` is m × n, row-major: a[r * n + k] = what control k at weight 1 does to row r. `rowWeight` has m entries ≥ 0,
 * or is a list of such sets (e.g. one for open lips, one for closures), chosen per frame by `solve`'s `set`.
 */
/**
 * A held weight is freed when its pull into the box (its gradient) is at least this share of the strongest pull: freeing
 * the few strongest together, not only the strongest, takes fewer iterations (the solve of 52 shapes: 0.6–0.7 × the time of
 * one at a time, scripts/bench-avatar.ts); the optimum is the same (a convex problem has one), any one freed that should
 * stay held is stopped at its bound by the next step.
 */
const RELEASE_SHARE = 0.7;
export function createLipSolver(a: Float64Array, m: number, n: number, rowWeight: Float64Array | readonly Float64Array[], options: LipSolverOptions = {}): LipSolver {
  const lambda = options.smoothing ?? 0.4;
  const mu = options.damping ?? 0.5;
  // per set: H = AᵀCA + (λ + μ)I (n × n, symmetric), AtC = AᵀC (n × m)
  const sets = (Array.isArray(rowWeight) ? rowWeight : [rowWeight]) as readonly Float64Array[];
  const hs: Float64Array[] = [], atcs: Float64Array[] = [];
  let scale = 0;
  for (const c of sets) {
    const hh = new Float64Array(n * n), at = new Float64Array(n * m);
    for (let k = 0; k < n; k++) {
      for (let r = 0; r < m; r++) at[k * m + r] = a[r * n + k] * c[r];
      for (let j = 0; j <= k; j++) {
        let s = 0;
        for (let r = 0; r < m; r++) s += at[k * m + r] * a[r * n + j];
        hh[k * n + j] = hh[j * n + k] = s;
      }
      hh[k * n + k] += lambda + mu;
      scale = Math.max(scale, hh[k * n + k]);
    }
    hs.push(hh);
    atcs.push(at);
  }
  let h = hs[0], atc = atcs[0];
  const kktTolerance = 1e-9 * Math.max(1, scale);
  const maxIterations = 3 * n + 10;

  const w = new Float64Array(n);
  const g = new Float64Array(n);
  /** −1: held at 0, +1: held at 1, 0: free. */
  const state = new Int8Array(n).fill(-1);
  /** The free weights, in the order the factor's rows have them; kept across frames. */
  const free = new Int32Array(n);
  let count = 0;
  const l = new Float64Array(n * n); // Cholesky factor of H_FF, row i of the factor at l[i * n …]
  /** The factor is that of the current free list under row-weight set `factorSet`. */
  let factored = false;
  let factorSet = -1;
  const x = new Float64Array(n); // the free block's solution
  let iterations = 0;

  /** L Lᵀ = H_FF from scratch (H is positive definite: the λ + μ on its diagonal). O(|F|³). */
  const factorize = (): void => {
    for (let i = 0; i < count; i++) appendRow(i);
    factored = true;
  };
  /** Row i of the factor from rows 0 … i−1 (adding free[i] to an existing factor). O(|F|²). */
  const appendRow = (i: number): void => {
    const ki = free[i] * n;
    for (let j = 0; j <= i; j++) {
      let s = h[ki + free[j]];
      for (let p = 0; p < j; p++) s -= l[i * n + p] * l[j * n + p];
      l[i * n + j] = i === j ? Math.sqrt(s) : s / l[j * n + j];
    }
  };
  const v = new Float64Array(n); // scratch of removeAt
  const active = new Int32Array(n); // scratch of the KKT check: the weights not 0
  const pull = new Float64Array(n); // scratch of the KKT check: each held weight's pull into the box
  /**
   * Drops free[p] from the free list and its row and column from the factor: the rows below move up and
   * their block takes a rank-one update with the dropped column (Givens-like, O(|F|²); Golub & Van Loan §6.5.4).
   */
  const removeAt = (p: number): void => {
    const k = count - 1 - p;
    for (let t = 0; t < k; t++) v[t] = l[(p + 1 + t) * n + p];
    for (let t = 0; t < k; t++) {
      const from = (p + 1 + t) * n, to = (p + t) * n;
      for (let j = 0; j < p; j++) l[to + j] = l[from + j];
      for (let j = p + 1; j <= p + 1 + t; j++) l[to + j - 1] = l[from + j];
    }
    for (let a = 0; a < k; a++) {
      const d = (p + a) * n + (p + a);
      const lkk = l[d], va = v[a], r = Math.sqrt(lkk * lkk + va * va), c = r / lkk, sn = va / lkk;
      l[d] = r;
      for (let i = a + 1; i < k; i++) {
        const e = (p + i) * n + (p + a);
        l[e] = (l[e] + sn * v[i]) / c;
        v[i] = c * v[i] - sn * l[e];
      }
    }
    for (let i = p; i < count - 1; i++) free[i] = free[i + 1];
    count--;
  };
  const ones = new Int32Array(n); // scratch of solveFree: the weights held at 1
  /** The exact minimiser over the free weights with the others held, into x (by the factor). */
  const solveFree = (): void => {
    const hh = h, ll = l; // local names for the closure's typed arrays: the loops then load them once (bench-avatar.ts)
    let held = 0;
    for (let j = 0; j < n; j++) if (state[j] > 0) ones[held++] = j;
    // right-hand side: g_F − H_FB w_B (those held at 0 add nothing)
    for (let i = 0; i < count; i++) {
      const o = free[i] * n;
      let s = g[free[i]];
      for (let q = 0; q < held; q++) s -= hh[o + ones[q]];
      x[i] = s;
    }
    // L y = b, row by row
    for (let i = 0; i < count; i++) {
      const o = i * n;
      let s = x[i];
      for (let p = 0; p < i; p++) s -= ll[o + p] * x[p];
      x[i] = s / ll[o + i];
    }
    // Lᵀ x = y, column by column: each x_i found subtracts its row of L from the ones above it (row access, not a stride)
    for (let i = count - 1; i >= 0; i--) {
      const o = i * n;
      const xi = x[i] / ll[o + i];
      x[i] = xi;
      for (let p = 0; p < i; p++) x[p] -= ll[o + p] * xi;
    }
  };

  const solver: LipSolver = {
    n,
    m,
    weights: w,
    get sweeps() {
      return iterations;
    },
    solve(t, set = 0) {
      if (set !== factorSet || !hs[set]) {
        factorSet = hs[set] ? set : 0;
        h = hs[factorSet];
        atc = atcs[factorSet];
        factored = false;
      }
      for (let k = 0; k < n; k++) {
        let s = lambda * w[k];
        const o = k * m;
        for (let r = 0; r < m; r++) s += atc[o + r] * t[r];
        g[k] = s;
      }
      iterations = 0;
      while (iterations < maxIterations) {
        iterations++;
        if (count > 0) {
          if (!factored) factorize();
          solveFree();
          // step from the current (feasible) weights toward the free block's minimiser, stopping at the first bound
          let step = 1, blocking = -1, bound = 0;
          for (let i = 0; i < count; i++) {
            const k = free[i], d = x[i] - w[k];
            if (x[i] < 0 && d < 0) { const s = -w[k] / d; if (s < step) { step = s; blocking = i; bound = -1; } }
            else if (x[i] > 1 && d > 0) { const s = (1 - w[k]) / d; if (s < step) { step = s; blocking = i; bound = 1; } }
          }
          for (let i = 0; i < count; i++) w[free[i]] += step * (x[i] - w[free[i]]);
          if (blocking >= 0) {
            // the blocking weight is held at its bound; its row leaves the factor
            const k = free[blocking];
            w[k] = bound < 0 ? 0 : 1;
            state[k] = bound;
            removeAt(blocking);
            continue;
          }
        }
        // optimal on this free set: free the held weights whose gradient points into the box most, if any
        // ((H w)_k over the weights that are not 0: the free ones and those held at 1)
        const hh = h; // local name: the loop loads it once (bench-avatar.ts)
        let nonzero = 0;
        for (let j = 0; j < n; j++) if (w[j] !== 0) active[nonzero++] = j;
        let strongest = 0; // (not kktTolerance: a number read from the closure would keep this one boxed, one allocation a frame)
        for (let k = 0; k < n; k++) {
          if (state[k] === 0) continue;
          let q = -g[k];
          const o = k * n;
          for (let i = 0; i < nonzero; i++) q += hh[o + active[i]] * w[active[i]];
          pull[k] = state[k] < 0 ? -q : q; // at 0 a negative gradient, at 1 a positive one, wants in
          if (pull[k] > strongest) strongest = pull[k];
        }
        if (strongest <= kktTolerance) break; // every held weight wants to stay: optimal (KKT)
        const before = count;
        for (let k = 0; k < n; k++) if (state[k] !== 0 && pull[k] > kktTolerance && pull[k] >= RELEASE_SHARE * strongest) free[count++] = k;
        for (let i = before; i < count; i++) {
          state[free[i]] = 0;
          if (factored) appendRow(i); // one more row each: O(|F|²), not a new factorisation
        }
      }
      return w;
    },
    predict(out) {
      for (let r = 0; r < m; r++) {
        let s = 0;
        const o = r * n;
        for (let k = 0; k < n; k++) s += a[o + k] * w[k];
        out[r] = s;
      }
      return out;
    },
    reset() {
      w.fill(0);
      state.fill(-1);
      count = 0;
      factored = false;
    },
  };
  return solver;
}
