// The type test of the physics entry, as Node code would use it.

import { B_CRIT, deflectionFromInfinity, shadowAngularRadius, traceRay, cameraRay, type Trace, kerrCamera, marchKerr, kerrDiskIsco, criticalCurve, resolveQuality, resolveScene, tracePixel, traceImage, type PixelTrace } from 'interstellar-black-hole/physics';

const { origin, direction } = cameraRay({ position: [0, 0, 20] }, 64, 36, 32, 18);
const trace: Trace = traceRay(origin, direction, { quality: 'reference', record: true });
const escaped: boolean = trace.fate === 'escaped';
const sky = trace.skyDirection?.[0] ?? 0;
const alpha: number = deflectionFromInfinity(2 * B_CRIT);
const psi: number = shadowAngularRadius(20, 'static');
// @ts-expect-error the camera model is 'static' or 'coordinate'
shadowAngularRadius(20, 'pinhole');
// @ts-expect-error an origin is three numbers
traceRay([0, 20], direction);

// A spinning hole's ray, its disk edge and its shadow's edge.
const kerr = marchKerr(kerrCamera(0.9, [0, 1, 20]), [0, 0, -1], resolveQuality('default'));
const captured: boolean = kerr.fate === 'horizon';
const inner: number = kerrDiskIsco(0.9);
const edge: number = criticalCurve(0.9, Math.PI / 2)[0].alpha;
// @ts-expect-error a Kerr camera needs a spin
kerrCamera([0, 1, 20]);

// A pixel of a scene, by the shader's CPU twin: the march the spin and the preset choose.
const pixel: PixelTrace = tracePixel(resolveScene({ spin: 0.9 }), 64, 36, 32.5, 18.5);
const g: number | null = pixel.g;
const fates: string[] = traceImage(resolveScene({}), 8, 5).map((t) => t.fate);
// @ts-expect-error a pixel needs a resolved scene, not options
tracePixel({ spin: 0.9 }, 64, 36, 32.5, 18.5);

export { escaped, sky, alpha, psi, captured, inner, edge, g, fates };
