// <black-hole-view> as a guest in a page: a drag orbits at half resolution and
// refines; a plain wheel scrolls the page (with a hint), Ctrl + wheel zooms;
// controls="greedy" takes every gesture and controls="none" none; every
// attribute is a property; changing one attribute keeps the reader's orbit;
// events, the accessible name, reduced motion and toBlob.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { usePage } from './harness.js';

const centre = async (page, id) => page.$eval(`#${id}`, (el) => {
  const r = el.getBoundingClientRect();
  return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
});
const settled = (page, id) => page.waitForFunction((v) => !document.getElementById(v).moving, {}, id);

describe('<black-hole-view> interaction', () => {
  const context = usePage('/tests/pages/element.html');
  beforeAll(() => context.page.setViewport({ width: 400, height: 400 }));
  afterAll(() => expect(context.errors).toEqual([]));

  it('orbits on drag at half resolution, then refines to full', async () => {
    // Ready means compiled; the canvas takes its CSS size at the view's first frame, a turn later.
    await context.page.waitForFunction(() => document.getElementById('one').renderer.stats.frames > 0);
    const before = await context.page.evaluate(() => window.state('one'));
    expect(before.buffer).toEqual([320, 180]);
    await context.page.mouse.move(160, 90);
    await context.page.mouse.down();
    await context.page.mouse.move(200, 70, { steps: 4 });
    await context.page.mouse.up();
    // During the move the renderer was at half resolution (recorded by the page at each camera event).
    const moves = await context.page.evaluate(() => window.cameraEvents.one);
    expect(moves).toHaveLength(4);
    for (const move of moves) expect(move.at).toEqual({ moving: true, pixelRatio: 0.5 });
    const moving = moves.at(-1);
    expect(moving.azimuth).toBeLessThan(before.azimuth); // dragging right turns the camera left round the hole
    expect(moving.inclination).toBeGreaterThan(before.inclination); // dragging up lowers the camera, as orbit controls do
    // Once the motion stops it refines to full resolution by itself.
    await context.page.waitForFunction(() => {
      const s = window.state('one');
      return !s.moving && s.pixelRatio === 1 && s.buffer[0] === 320 && s.buffer[1] === 180;
    }, {});
    const after = await context.page.evaluate(() => window.state('one'));
    expect(after.state).toBe('ready');
    const other = await context.page.evaluate(() => window.state('two'));
    expect(other.azimuth).toBe(0); // the second element did not move
    expect(other.distance).toBe(30);
    const events = await context.page.evaluate(() => window.cameraEvents.one);
    expect(events.length).toBeGreaterThan(0);
    expect(events.at(-1)).toMatchObject({ distance: after.distance, inclination: after.inclination, azimuth: after.azimuth, source: 'user-interaction' });
  });

  it('lets a plain wheel scroll the page (and says how to zoom); Ctrl + wheel zooms', async () => {
    const { page } = context;
    const before = await page.evaluate(() => window.state('two'));
    const at = await centre(page, 'two');
    // The hint shows for a moment: record it when it appears, so that a slow machine that looks late still sees it.
    await page.evaluate(() => {
      const hint = document.getElementById('two').shadowRoot.querySelector('.hint');
      window.hintSeen = null;
      new MutationObserver(() => {
        if (hint.classList.contains('shown')) window.hintSeen ??= { shown: true, text: hint.textContent };
      }).observe(hint, { attributes: true, attributeFilter: ['class'] });
    });
    await page.mouse.move(at.x, at.y);
    await page.mouse.wheel({ deltaY: 120 });
    await page.waitForFunction(() => window.scrollY > 0, {});
    await page.waitForFunction(() => window.hintSeen !== null, {});
    expect(await page.evaluate(() => window.hintSeen)).toEqual({ shown: true, text: 'Ctrl + scroll to zoom' });
    expect((await page.evaluate(() => window.state('two'))).distance).toBe(before.distance);

    const scrolled = await page.evaluate(() => window.scrollY);
    const now = await centre(page, 'two');
    await page.mouse.move(now.x, now.y);
    await page.keyboard.down('Control');
    await page.mouse.wheel({ deltaY: -100 });
    await page.keyboard.up('Control');
    await page.waitForFunction((d) => window.state('two').distance < d, {}, before.distance);
    expect((await page.evaluate(() => window.state('two'))).distance).toBeCloseTo(before.distance * Math.exp(-0.2), 9);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrolled); // the zoom did not scroll the page
    await settled(page, 'two');
    await page.evaluate(() => window.scrollTo(0, 0));
  });

  it('turns with the arrow keys when focused', async () => {
    const before = await context.page.evaluate(() => window.state('two'));
    await context.page.focus('#two');
    await context.page.keyboard.press('ArrowLeft');
    await context.page.keyboard.press('ArrowUp');
    const turned = await context.page.evaluate(() => window.state('two'));
    expect(turned.azimuth).toBeCloseTo(before.azimuth + 5, 9);
    expect(turned.inclination).toBeCloseTo(before.inclination - 5, 9);
    expect(Math.hypot(...turned.position)).toBeCloseTo(turned.distance, 9);
    await settled(context.page, 'two');
  });

  it('keeps the reader’s orbit through changes of exposure, quality, effects and size', async () => {
    const { page } = context;
    const at = await centre(page, 'one');
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x - 50, at.y + 20, { steps: 3 });
    await page.mouse.up();
    await settled(page, 'one');
    const orbit = await page.evaluate(() => window.state('one'));
    const loadsBefore = await page.evaluate(() => window.loads.one.length);
    await page.evaluate(async () => {
      const view = document.getElementById('one');
      view.setAttribute('exposure', '1.5');
      view.quality = 'default';
      view.setAttribute('effects', '-stars');
      view.style.width = '300px';
      await new Promise((resolve) => view.addEventListener('load', resolve, { once: true }));
    });
    const after = await page.evaluate(() => window.state('one'));
    expect(after.options.exposure).toBe(1.5);
    expect(after.options.quality).toBe('default');
    expect(after.options.effects.stars).toBe(false);
    expect({ distance: after.distance, inclination: after.inclination, azimuth: after.azimuth })
      .toEqual({ distance: orbit.distance, inclination: orbit.inclination, azimuth: orbit.azimuth });
    expect(after.position).toEqual(orbit.position);
    // One load per newly compiled program: back to the first effects compiles nothing new, so no event.
    expect(await page.evaluate(() => window.loads.one.length)).toBe(loadsBefore + 1);
    await page.evaluate(async () => {
      const view = document.getElementById('one');
      view.removeAttribute('effects');
      view.quality = 'draft';
      view.style.width = '';
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    });
    expect(await page.evaluate(() => window.loads.one.length)).toBe(loadsBefore + 1);
    // Changing one orbit attribute changes that coordinate alone.
    await page.evaluate(() => document.getElementById('one').setAttribute('distance', '25'));
    const moved = await page.evaluate(() => window.state('one'));
    expect(moved).toMatchObject({ distance: 25, inclination: orbit.inclination, azimuth: orbit.azimuth });
    expect(await page.evaluate(() => window.cameraEvents.one.at(-1).source)).toBe('none');
  });

  it('mirrors every attribute as a property that reads back the current value', async () => {
    const result = await context.page.evaluate(() => {
      const view = document.getElementById('two');
      const read = () => ({ distance: view.distance, inclination: view.inclination, azimuth: view.azimuth, fov: view.fov, quality: view.quality, exposure: view.exposure, time: view.time, diskOuter: view.diskOuter, pixelRatio: view.pixelRatio, cameraModel: view.cameraModel, effects: view.effects, output: view.output, controls: view.controls, alt: view.alt, readout: view.readout, memoryBudget: view.memoryBudget });
      const initial = read();
      view.fov = 50;
      view.readout = true;
      const memoryField = view.shadowRoot.querySelector('[data-field="memory"]').textContent;
      const held = { own: view.renderer.stats.bytesHeld / 2 ** 20, shared: view.renderer.stats.sharedBytes / 2 ** 20 };
      view.memoryBudget = 512;
      view.diskOuter = 10;
      view.cameraModel = 'coordinate';
      const written = { ...read(), fovAttribute: view.getAttribute('fov'), readoutAttribute: view.hasAttribute('readout'), diskOuterAttribute: view.getAttribute('disk-outer'), memoryBudgetAttribute: view.getAttribute('memory-budget'), options: view.renderer.options, memoryField, held };
      view.fov = null;
      view.readout = false;
      view.memoryBudget = null;
      view.diskOuter = null;
      view.cameraModel = null;
      // The attribute still says distance 30 while the reader has zoomed: setting the property goes back to it.
      view.distance = 30;
      const reset = { ...read(), fovAttribute: view.getAttribute('fov'), options: view.renderer.options };
      return { initial, written, reset };
    });
    expect(result.initial).toMatchObject({ fov: 45, quality: 'draft', exposure: 1, time: 2, diskOuter: 12, pixelRatio: 1, cameraModel: null, effects: '', output: 'color', controls: 'cooperative', alt: null, readout: false, memoryBudget: null });
    expect(result.initial.distance).toBeLessThan(30); // zoomed by the wheel test: the property is where the reader is
    expect(result.written).toMatchObject({ fov: 50, fovAttribute: '50', readout: true, readoutAttribute: true, diskOuter: 10, diskOuterAttribute: '10', cameraModel: 'coordinate', memoryBudget: 512, memoryBudgetAttribute: '512' });
    expect(result.written.options.memoryBudget).toBe(512);
    // The readout says what the view holds, and the page's shared textures where it reads any.
    const { own, shared } = result.written.held;
    expect(result.written.memoryField).toBe(`${own.toFixed(1)} MiB${shared ? ` + ${shared.toFixed(1)} MiB shared` : ''}`);
    expect(result.written.options.camera.fov).toBe(50);
    expect(result.written.options.disk.outer).toBe(10);
    expect(result.reset).toMatchObject({ fov: 45, fovAttribute: null, readout: false, diskOuter: 12, distance: 30, memoryBudget: null });
    expect(result.reset.options.camera.fov).toBe(45);
    expect(Math.hypot(...result.reset.options.camera.position)).toBeCloseTo(30, 9);
  });

  it('spins the hole by attribute or property, keeps the reader’s orbit, recompiles only to or from spin 0, and names what it refuses', async () => {
    const result = await context.page.evaluate(async () => {
      const view = document.getElementById('two');
      const frames = () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      const before = window.state('two');
      const loaded = new Promise((resolve) => view.addEventListener('load', (e) => resolve(e.detail.programKey), { once: true }));
      view.spin = 0.9;
      const programKey = await loaded;
      await frames();
      const spun = { spin: view.spin, attribute: view.getAttribute('spin'), option: view.renderer.options.spin, programKey, position: window.state('two').position };
      const loads = window.loads.two.length;
      view.setAttribute('spin', '-0.5'); // the other way: a uniform, the same program
      await frames();
      const sameProgram = window.loads.two.length === loads && view.renderer.options.spin === -0.5;
      const messages = [];
      view.addEventListener('error', (e) => messages.push(e.message), { once: true });
      view.setAttribute('spin', '1.5');
      const refused = { state: view.state, message: messages[0] };
      view.quality = 'seed';
      view.setAttribute('spin', '0.5');
      const seed = view.shadowRoot.querySelector('[part="message"]').textContent;
      view.quality = 'draft';
      view.removeAttribute('spin');
      await frames();
      return { before, spun, sameProgram, refused, seed, after: { spin: view.spin, option: view.renderer.options.spin, state: view.state, position: window.state('two').position } };
    });
    expect(result.spun).toMatchObject({ spin: 0.9, attribute: '0.9', option: 0.9 });
    expect(result.spun.programKey).toMatch(/^draft\/zamo\//);
    expect(result.spun.position).toEqual(result.before.position); // the reader's orbit stays
    expect(result.sameProgram).toBe(true);
    expect(result.refused.message).toMatch(/spin: must lie in \(-1, 1\), got 1.5/);
    expect(result.refused.state).toBe('error');
    expect(result.seed).toMatch(/the seed preset \(method 'verlet'\) is Schwarzschild-only/);
    expect(result.after).toMatchObject({ spin: 0, option: 0, state: 'ready' });
    expect(result.after.position).toEqual(result.before.position);
  });

  it('controls="greedy" zooms on a plain wheel and takes touches; controls="none" listens to nothing', async () => {
    const { page } = context;
    const styles = await page.evaluate(() => Object.fromEntries(['one', 'greedy', 'still'].map((id) => {
      const view = document.getElementById(id).shadowRoot.querySelector('.view');
      return [id, { touchAction: getComputedStyle(view).touchAction, tabIndex: view.getAttribute('tabindex') }];
    })));
    expect(styles).toEqual({
      one: { touchAction: 'pan-y', tabIndex: '0' },
      greedy: { touchAction: 'none', tabIndex: '0' },
      still: { touchAction: 'auto', tabIndex: null },
    });
    for (const [id, zooms] of [['greedy', true], ['still', false]]) {
      await page.evaluate((v) => document.getElementById(v).scrollIntoView({ block: 'center' }), id);
      const before = await page.evaluate((v) => window.state(v).distance, id);
      const scrollBefore = await page.evaluate(() => window.scrollY);
      const at = await centre(page, id);
      await page.mouse.move(at.x, at.y);
      await page.mouse.wheel({ deltaY: 100 });
      if (zooms) {
        await page.waitForFunction((v, d) => window.state(v).distance > d, {}, id, before);
        expect(await page.evaluate(() => window.scrollY)).toBe(scrollBefore); // greedy: the view took the wheel
        await settled(page, id);
      } else {
        await page.waitForFunction((s) => window.scrollY !== s, {}, scrollBefore);
        const now = await centre(page, id);
        await page.mouse.move(now.x, now.y);
        await page.mouse.down();
        await page.mouse.move(now.x + 40, now.y, { steps: 3 });
        await page.mouse.up();
        expect(await page.evaluate((v) => window.state(v), id)).toMatchObject({ distance: before, azimuth: 0, moving: false });
      }
    }
    await page.evaluate(() => window.scrollTo(0, 0));
  });

  it('names the picture by alt, leaves the host’s role to the author, and follows reduced motion live', async () => {
    const { page } = context;
    const names = await page.evaluate(() => Object.fromEntries(['one', 'greedy', 'still'].map((id) => {
      const el = document.getElementById(id);
      const view = el.shadowRoot.querySelector('.view');
      return [id, { role: view.getAttribute('role'), label: view.getAttribute('aria-label'), hostRole: el.getAttribute('role') }];
    })));
    expect(names.one).toEqual({ role: 'img', label: 'A black hole rendered live; drag sideways to orbit, Ctrl + scroll or pinch to zoom, arrow keys when focused', hostRole: null });
    expect(names.greedy).toEqual({ role: 'img', label: 'A greedy view', hostRole: 'region' });
    expect(names.still.label).toBe('A black hole rendered live');
    await page.evaluate(() => { document.getElementById('one').alt = 'Renamed'; });
    expect(await page.$eval('#one', (el) => el.shadowRoot.querySelector('.view').getAttribute('aria-label'))).toBe('Renamed');

    // A view with no fixed time animates, until the reader asks for less motion (and again after).
    const animated = () => page.evaluate(() => document.getElementById('one').animated);
    await page.evaluate(() => document.getElementById('one').removeAttribute('time'));
    expect(await animated()).toBe(true);
    await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    await page.waitForFunction(() => document.getElementById('one').animated === false, {});
    await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'no-preference' }]);
    await page.waitForFunction(() => document.getElementById('one').animated === true, {});
    await page.evaluate(() => document.getElementById('one').setAttribute('time', '2'));
  });

  it('turns about the axis at full size, drawing from its stored rays turned', async () => {
    const result = await context.page.evaluate(async () => {
      const view = document.getElementById('two');
      await view.renderer.ready;
      const ratios = [];
      const kinds = [];
      // The turned frame's programs compile the first time the camera turns: until then it marches.
      // Each step waits for a frame to be shown (a sliced one takes several animation frames).
      for (let i = 0; i < 60 && kinds.at(-1) !== 'rotated'; i++) {
        const shown = view.renderer.stats.frames;
        view.moveCamera({ azimuth: 0.5 });
        ratios.push(view.renderer.options.pixelRatio);
        while (view.renderer.stats.frames === shown) await new Promise((resolve) => requestAnimationFrame(resolve));
        kinds.push(view.renderer.stats.frameKind);
      }
      return { ratios, kinds, base: view.basePixelRatio, path: view.renderer.stats.path };
    });
    expect(result.path).toBe('split');
    expect(result.ratios.every((ratio) => ratio === result.base)).toBe(true);
    expect(result.kinds.at(-1)).toBe('rotated');
    // A bound for a hang: until the turned programs compile each step marches, and under the whole suite's
    // load (one GPU process for every Chromium test) one fresh-clone run passed 120 s here (28 s in an earlier one).
  }, 300000);

  it('saves the current frame as a full-resolution PNG, even in the middle of a move', async () => {
    const { page } = context;
    const result = await page.evaluate(async () => {
      const view = document.getElementById('two');
      view.moveCamera({ azimuth: 3, inclination: 1 }); // a step of an orbit off the axis, as a drag makes: half resolution until it settles
      const movingRatio = view.renderer.options.pixelRatio;
      const blob = await view.toBlob();
      const bitmap = await createImageBitmap(blob);
      const canvas = Object.assign(document.createElement('canvas'), { width: bitmap.width, height: bitmap.height });
      const context2d = canvas.getContext('2d');
      context2d.drawImage(bitmap, 0, 0);
      const data = context2d.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let lit = 0;
      for (let i = 0; i < data.length; i += 4) if (data[i] + data[i + 1] + data[i + 2] > 60) lit++;
      const signature = [...new Uint8Array(await blob.slice(0, 8).arrayBuffer())];
      return { movingRatio, type: blob.type, width: bitmap.width, height: bitmap.height, lit, signature, shadow: [...context2d.getImageData(160, 80, 1, 1).data] };
    });
    expect(result.movingRatio).toBe(0.5);
    expect(result).toMatchObject({ type: 'image/png', width: 320, height: 180 });
    expect(result.signature).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
    expect(result.lit).toBeGreaterThan(320 * 180 * 0.03); // the disk is in the picture
    expect(result.shadow[0] + result.shadow[1] + result.shadow[2]).toBeLessThan(30); // and the shadow just above its middle
  });

  it('plays a motion along its path: an orbit keeps its radius, a fall goes through the horizon and ends at r = 0.05; a drag or pause() stops it', async () => {
    const { page } = context;
    const orbit = await page.evaluate(async () => {
      const view = document.getElementById('orbiter');
      view.scrollIntoView({ block: 'center' }); // off screen a view does not draw, and its clock waits
      const before = { ...view.view };
      const frames = (n) => new Promise((resolve) => {
        const step = (k) => (k ? requestAnimationFrame(() => step(k - 1)) : resolve());
        step(n);
      });
      view.play();
      await frames(8);
      const playing = view.playing;
      const camera = view.renderer.options.camera;
      // The program the playing camera asks for: the frame that draws it waits its turn on the page's one
      // context (behind the other views' bands), so no frame need have started within these eight frames.
      const programKey = view.renderer.programKey;
      const radial = camera.position.reduce((sum, c, i) => sum + c * camera.velocity[i], 0);
      view.pause();
      const paused = { ...view.view };
      await frames(4);
      return { before, playing, moved: { ...view.view }, paused, radial, speed: Math.hypot(...camera.velocity), sources: window.cameraEvents.orbiter.map((e) => e.source), programKey };
    });
    expect(orbit.playing).toBe(true);
    expect(orbit.paused.distance).toBeCloseTo(10, 9);
    expect(orbit.paused.azimuth).toBeGreaterThan(orbit.before.azimuth); // along ŷ × r̂
    expect(orbit.moved).toEqual(orbit.paused); // paused: nothing moves
    expect(Math.abs(orbit.radial)).toBeLessThan(1e-9); // the velocity is the orbit's tangent
    expect(orbit.speed).toBeCloseTo(Math.sqrt(0.5 / 9), 9);
    expect(orbit.sources).toContain('motion');
    expect(orbit.programKey).toContain('+moving');

    const fall = await page.evaluate(async () => {
      const view = document.getElementById('faller');
      view.scrollIntoView({ block: 'center' });
      const seen = [];
      const record = (e) => e.detail.source === 'motion' && seen.push({ distance: e.detail.distance, frames: view.renderer.stats.frames, state: view.dataset.state });
      view.addEventListener('camera-change', record);
      const ended = new Promise((resolve) => view.addEventListener('motion-end', (e) => resolve(e.detail), { once: true }));
      view.play();
      const detail = await ended;
      view.removeEventListener('camera-change', record);
      // At the end the view draws the camera where it stopped (its program compiled in the background first).
      const framesAtEnd = view.renderer.stats.frames;
      await new Promise((resolve) => {
        const check = () => (view.renderer.stats.frames > framesAtEnd && view.renderer.stats.programKey.includes('+rain') ? resolve() : requestAnimationFrame(check));
        check();
      });
      const inside = seen.filter((s) => s.distance < 1);
      return { detail, playing: view.playing, distance: view.distance, camera: view.renderer.options.camera, seenInside: inside.length, states: [...new Set([...seen.map((s) => s.state), view.dataset.state])], key: view.renderer.stats.programKey };
    });
    expect(fall.detail.distance).toBeCloseTo(0.05, 12);
    expect(fall.playing).toBe(false);
    expect(fall.distance).toBeCloseTo(0.05, 12);
    // Inside it is the rain camera, its motion named (no hovering observer there measures a velocity).
    expect([fall.camera.motion, fall.camera.velocity]).toEqual(['fall', undefined]);
    expect(fall.seenInside).toBeGreaterThanOrEqual(1); // its path went on inside the horizon, not stopped at it
    expect(fall.key).toContain('+rain'); // and drew there
    expect(fall.states).not.toContain('error');

    // A drag takes over from the clock.
    await page.evaluate(() => document.getElementById('orbiter').scrollIntoView({ block: 'center' }));
    await page.evaluate(() => document.getElementById('orbiter').play());
    const at = await centre(page, 'orbiter');
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 20, at.y, { steps: 2 });
    await page.mouse.up();
    expect(await page.evaluate(() => document.getElementById('orbiter').playing)).toBe(false);
    await page.evaluate(() => window.scrollTo(0, 0));
  });
});
