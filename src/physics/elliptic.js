// Carlson's symmetric elliptic integral R_F and the Legendre forms built on it.
// Reference: B. C. Carlson, "Numerical computation of real or complex elliptic
// integrals", Numer. Algorithms 10 (1995) 13–26; DLMF §19.16, §19.25, §19.36.

/** R_F(x, y, z) = ½ ∫₀^∞ dt / √((t+x)(t+y)(t+z)), x, y, z ≥ 0, at most one zero. */
export function carlsonRF(x, y, z) {
  if (!(x >= 0 && y >= 0 && z >= 0) || x + y === 0 || x + z === 0 || y + z === 0) {
    throw new RangeError(`carlsonRF: arguments must be non-negative with at most one zero, got ${x}, ${y}, ${z}`);
  }
  // Duplication until the arguments agree to ~1e-3; the fifth-order series
  // below then leaves an error of order (1e-3)^6, below double round-off.
  for (let i = 0; i < 200; i++) {
    const A = (x + y + z) / 3;
    const dx = 1 - x / A;
    const dy = 1 - y / A;
    const dz = 1 - z / A;
    if (Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz)) < 1e-3) {
      const E2 = dx * dy - dz * dz;
      const E3 = dx * dy * dz;
      return (1 - E2 / 10 + E3 / 14 + (E2 * E2) / 24 - (3 * E2 * E3) / 44) / Math.sqrt(A);
    }
    const sx = Math.sqrt(x);
    const sy = Math.sqrt(y);
    const sz = Math.sqrt(z);
    const lambda = sx * sy + sx * sz + sy * sz;
    x = (x + lambda) / 4;
    y = (y + lambda) / 4;
    z = (z + lambda) / 4;
  }
  throw new Error('carlsonRF: did not converge');
}

/** Complete elliptic integral of the first kind, given 1 − m (precise near m = 1). */
export const ellipticKc = (oneMinusM) => carlsonRF(0, oneMinusM, 1);

/** Incomplete F(ζ | m) = sin ζ · R_F(cos²ζ, 1 − m sin²ζ, 1). */
export function ellipticF(zeta, m) {
  const s = Math.sin(zeta);
  const c = Math.cos(zeta);
  return s * carlsonRF(c * c, 1 - m * s * s, 1);
}

/**
 * ∫_y^x dt / √(f₁ f₂ f₃) for three linear factors positive on (y, x), given
 * their square roots at both ends (X_i = √f_i(x), Y_i = √f_i(y)):
 * 2 R_F(U₁₂², U₁₃², U₂₃²), U_ij = (X_i X_j Y_k + Y_i Y_j X_k)/(x − y)
 * (Carlson 1988, Math. Comp. 51, 267, eq. 2.1–2.3; DLMF 19.29.4).
 */
export function cubicIntegral(X, Y, width) {
  const U = (i, j, k) => (X[i] * X[j] * Y[k] + Y[i] * Y[j] * X[k]) / width;
  const u12 = U(0, 1, 2);
  const u13 = U(0, 2, 1);
  const u23 = U(1, 2, 0);
  return 2 * carlsonRF(u12 * u12, u13 * u13, u23 * u23);
}
