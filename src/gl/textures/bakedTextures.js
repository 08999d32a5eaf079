// The textures a context bakes or uploads for the renderers drawing with it
// (the disk's noise, the galactic band's dust, the sky's stars and Milky
// Way), each made once per context for every renderer that asks for the same
// one: a page's views share them (src/gl/page/pageContext.js), as they share
// programs. Each renderer ("owner") holds at most one disk texture and one
// sky at a time; one no owner holds any more is deleted.

import { createDiskTexture, diskTextureSize } from './diskTexture.js';
import { createGalaxyTexture } from './galaxyTexture.js';
import { createSkyTextures } from './skyTextures.js';
import { createFullscreenTriangle } from '../frame/triangle.js';

/** Values made by key and shared: take(owner, key) gives the owner that key's (its previous one let go). */
function createShared(make) {
  const entries = new Map(); // key → { value, owners }
  const held = new Map(); // owner → key
  const release = (owner) => {
    const key = held.get(owner);
    if (key === undefined) return;
    held.delete(owner);
    const entry = entries.get(key);
    entry.owners.delete(owner);
    if (entry.owners.size === 0) {
      entry.value.dispose();
      entries.delete(key);
    }
  };
  return {
    take(owner, key) {
      if (held.get(owner) !== key) {
        release(owner);
        if (!entries.has(key)) entries.set(key, { value: make(), owners: new Set() });
        entries.get(key).owners.add(owner);
        held.set(owner, key);
      }
      return entries.get(key).value;
    },
    release,
    get bytes() {
      let bytes = 0;
      for (const { value } of entries.values()) bytes += value.bytes;
      return bytes;
    },
    dispose() {
      for (const { value } of entries.values()) value.dispose();
      entries.clear();
      held.clear();
    },
  };
}

export function createBakedTextures(gl) {
  const triangle = createFullscreenTriangle(gl); // the bakes' passes
  const drawTriangle = triangle.draw;
  const maxSize = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const disks = createShared(() => createDiskTexture(gl, drawTriangle));
  const skies = createShared(() => createSkyTextures(gl));
  const galaxy = createGalaxyTexture(gl, drawTriangle);
  return {
    /** The disk's baked noise for `disk` (`withMips`: RG16F with its mip levels): { texture, range, size }. */
    disk(owner, disk, withMips) {
      const { width, height, lnInner, span } = diskTextureSize(disk, maxSize);
      return disks.take(owner, `${width}x${height}/${lnInner}/${span}/${withMips}`).update(disk, withMips);
    },
    /** The galactic band's baked dust (one cube map for every owner). */
    galaxy: () => galaxy.update(),
    /** The sky's uniforms (skyTextures.js) for the scene's resolved sky, its prepared stars and the catalogue. */
    sky(owner, sky, prepared, catalog) {
      const key = `${prepared.key}|${sky.galaxy === 'catalog' ? (catalog ? 'catalog' : 'empty') : 'none'}`;
      return skies.take(owner, key).uniforms(sky, prepared, catalog);
    },
    /** An owner gone (disposed): what it alone held is deleted. */
    release(owner) {
      disks.release(owner);
      skies.release(owner);
    },
    /** GPU memory of every texture held, counted once however many owners share it. */
    get bytes() {
      return disks.bytes + skies.bytes + galaxy.bytes;
    },
    dispose() {
      disks.dispose();
      skies.dispose();
      galaxy.dispose();
      triangle.dispose();
    },
  };
}
