// The fixed scenes of the golden images and the twin tests. Each is defined by
// its options alone (time fixed), so every golden is reproducible from here.

import { orbitPosition } from '../../src/physics/camera.js';

export const GOLDEN_SIZE = { width: 320, height: 180 };

export const GOLDEN_SCENES = {
  'edge-on': { time: 12, camera: { position: orbitPosition(20, 85), fov: 45 } },
  tilted: { time: 12, camera: { position: orbitPosition(16, 70, 25), fov: 50 } },
  'face-on': { time: 12, camera: { position: [0, 20, 0], up: [0, 0, -1], fov: 55 } },
  fate: { time: 12, output: 'fate', quality: 'seed', camera: { position: orbitPosition(20, 85), fov: 45 } },
  'stars-only': { time: 12, effects: { disk: false, galaxy: false }, camera: { position: orbitPosition(15, 80, 40), fov: 60 } },
};
