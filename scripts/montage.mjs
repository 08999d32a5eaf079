// node scripts/montage.mjs out.png a.png b.png …: side by side, for looking at goldens.
import fs from 'node:fs';
import { PNG } from 'pngjs';
const [out, ...inputs] = process.argv.slice(2);
const images = inputs.map((f) => PNG.sync.read(fs.readFileSync(f)));
const width = images.reduce((s, im) => s + im.width, 0);
const height = Math.max(...images.map((im) => im.height));
const result = new PNG({ width, height });
let x0 = 0;
for (const im of images) {
  PNG.bitblt(im, result, 0, 0, im.width, im.height, x0, 0);
  x0 += im.width;
}
fs.writeFileSync(out, PNG.sync.write(result));
