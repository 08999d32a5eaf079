// Two frames' pixels compared, per colour channel, in 1/255: the largest and
// the mean absolute difference, how many pixels differ at all, by more than 2 and by more than 8.

export function difference(a, b) {
  let max = 0;
  let sum = 0;
  let pixels = 0;
  let over2 = 0;
  let over8 = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.data[i + c] - b.data[i + c]);
      worst = Math.max(worst, d);
      sum += d;
    }
    max = Math.max(max, worst);
    if (worst > 0) pixels++;
    if (worst > 2) over2++;
    if (worst > 8) over8++;
  }
  return { max, mean: sum / ((a.data.length / 4) * 3), pixels, over2, over8 };
}
