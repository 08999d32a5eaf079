// The sky a renderer draws: the catalogue (src/sky/catalog.js), fetched the
// first time a scene asks for it and shared by every renderer of the page,
// and what the CPU makes of the scene's stars (src/sky/skyStars.js: the list;
// its index, src/physics/starIndex.js; its mean light's mip levels,
// src/sky/starDensity.js), made once per page for the last few skies, since
// many views of one page draw the same sky. While the catalogue loads the
// frames draw without it, and stats.sky says 'loading'.

import { loadSky } from '../../sky/catalog.js';
import { skyStars } from '../../sky/skyStars.js';
import { buildStarIndex } from '../../physics/starIndex.js';
import { starDensityLevels } from '../../sky/starDensity.js';

const prepared = new Map(); // key → { key, stars, index, levels }
const PREPARED_SKIES = 4;
function prepareStars(key, sky, catalog) {
  if (!prepared.has(key)) {
    if (prepared.size >= PREPARED_SKIES) prepared.delete(prepared.keys().next().value);
    const stars = skyStars(sky, catalog);
    prepared.set(key, { key, stars, index: buildStarIndex(stars), levels: starDensityLevels(stars) });
  }
  return prepared.get(key);
}

/** `stats`: the renderer's (sky, skyError, stars are set here); `loaded()`: called once the catalogue is in. */
export function createSkyState(stats, loaded) {
  let catalog = null;
  let load = null;
  let error = null;
  const wantsCatalog = (scene) => scene.sky.stars === 'catalog' || (scene.sky.galaxy === 'catalog' && scene.options.effects.galaxy);
  return {
    /** Resolves once the catalogue `scene` needs is in (or could not be loaded: stats.skyError says why). */
    ready(scene) {
      if (!wantsCatalog(scene) || catalog || error) return Promise.resolve();
      load ??= loadSky().then((sky) => {
        catalog = sky;
        loaded();
      }, (reason) => {
        error = reason;
      });
      return load;
    },
    /**
     * What frame.js's prepare takes: { sky (the scene's, its stars' key saying whether the
     * catalogue is in), stars ({ key, stars, index, levels }: prepareStars'), catalog }.
     */
    input(scene) {
      const { sky } = scene;
      const key = `${sky.starsKey}${catalog ? '' : ':without the catalogue'}`;
      const stars = prepareStars(key, sky, catalog);
      stats.sky = Array.isArray(sky.stars) ? 'list' : sky.stars === 'procedural' ? 'procedural' : catalog ? 'catalog' : error ? 'unavailable' : 'loading';
      stats.skyError = error ? error.message : null;
      stats.stars = stars.stars.length;
      return { sky: { ...sky, starsKey: key }, stars, catalog };
    },
  };
}
