// The sky a renderer draws: the catalogue (src/sky/catalog.js), fetched the
// first time a scene asks for it and shared by every renderer of the page,
// and the list of stars the scene's sky option makes (src/sky/skyStars.js),
// made again only when it changes. While the catalogue loads the frames draw
// without it, and stats.sky says 'loading'.

import { loadSky } from '../../sky/catalog.js';
import { skyStars } from '../../sky/skyStars.js';

// The stars of a sky option, made once per page for the last few options (many views of one page draw the same sky).
const lists = new Map();
const LISTS = 4;
function starList(key, sky, catalog) {
  if (!lists.has(key)) {
    if (lists.size >= LISTS) lists.delete(lists.keys().next().value);
    lists.set(key, skyStars(sky, catalog));
  }
  return lists.get(key);
}

/** `stats`: the renderer's (sky, skyError, stars are set here); `loaded()`: called once the catalogue is in. */
export function createSkyState(stats, loaded) {
  let catalog = null;
  let load = null;
  let error = null;
  let list = null; // { key, stars }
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
    /** What frame.js's prepare takes: { sky (the scene's, its stars' key saying whether the catalogue is in), stars, catalog }. */
    input(scene) {
      const { sky } = scene;
      const key = `${sky.starsKey}${catalog ? '' : ':without the catalogue'}`;
      if (list?.key !== key) list = { key, stars: starList(key, sky, catalog) };
      stats.sky = Array.isArray(sky.stars) ? 'list' : sky.stars === 'procedural' ? 'procedural' : catalog ? 'catalog' : error ? 'unavailable' : 'loading';
      stats.skyError = error ? error.message : null;
      stats.stars = list.stars.length;
      return { sky: { ...sky, starsKey: key }, stars: list.stars, catalog };
    },
  };
}
