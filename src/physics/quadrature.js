// Adaptive Gauss–Kronrod (7–15 point) quadrature, for the exact reference's
// smooth integrals where no closed form is used. Nodes and weights: QUADPACK,
// which prints 33 digits; doubles keep 17 of them.
/* eslint-disable no-loss-of-precision */

const XGK = [
  0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
  0.741531185599394439863864773280788, 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
  0.207784955007898467600689403773245, 0,
];
const WGK = [
  0.02293532201052922496373200805897, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
  0.140653259715525918745189590510238, 0.16900472663926790282658342659855, 0.190350578064785409913256402421014,
  0.204432940075298892414161999234649, 0.209482141084727828012999174891714,
];
const WG = [0.129484966168869693270611432679082, 0.27970539148927666790146777142378, 0.381830050505118944950369775488975, 0.417959183673469387755102040816327];

function gk15(f, a, b) {
  const c = (a + b) / 2;
  const h = (b - a) / 2;
  const fc = f(c);
  let kronrod = fc * WGK[7];
  let gauss = fc * WG[3];
  for (let i = 0; i < 7; i++) {
    const s = f(c - h * XGK[i]) + f(c + h * XGK[i]);
    kronrod += WGK[i] * s;
    if (i % 2 === 1) gauss += WG[(i - 1) / 2] * s;
  }
  return { value: kronrod * h, error: Math.abs((kronrod - gauss) * h) };
}

/** ∫_a^b f, to absolute tolerance `tol` by bisecting the worst interval. */
export function integrate(f, a, b, tol = 1e-14, maxIntervals = 2000) {
  const intervals = [{ a, b, ...gk15(f, a, b) }];
  for (let n = 0; n < maxIntervals; n++) {
    let total = 0;
    let worst = 0;
    for (let i = 0; i < intervals.length; i++) {
      total += intervals[i].error;
      if (intervals[i].error > intervals[worst].error) worst = i;
    }
    if (total < tol) break;
    const { a: lo, b: hi } = intervals[worst];
    const mid = (lo + hi) / 2;
    intervals.splice(worst, 1, { a: lo, b: mid, ...gk15(f, lo, mid) }, { a: mid, b: hi, ...gk15(f, mid, hi) });
  }
  return intervals.reduce((sum, it) => sum + it.value, 0);
}
