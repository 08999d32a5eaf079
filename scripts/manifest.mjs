// custom-elements.json (the Custom Elements Manifest, schema 2.0) for editors
// and docs tools, made from the element's own tables in src/gl/element/attributes.js.
// `npm run manifest` writes it; prepack runs that; a unit test keeps the
// committed file equal to what this makes.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { ATTRIBUTE_TABLE, ELEMENT_EVENTS, ELEMENT_PARTS } from '../src/gl/element/attributes.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const MODULE = 'dist/lib/black-hole.js';

const typeText = (a) => {
  if (a.values) return a.values.map((v) => `'${v}'`).join(' | ') + (a.default === null ? ' | null' : '');
  return a.default === null ? `${a.type} | null` : a.type;
};
const defaultText = (a) => (a.default === null ? undefined : JSON.stringify(a.default));

export function buildManifest() {
  const attributes = ATTRIBUTE_TABLE.map((a) => ({
    name: a.attribute,
    fieldName: a.property,
    type: { text: typeText(a) },
    ...(defaultText(a) === undefined ? {} : { default: defaultText(a) }),
    description: a.description,
  }));
  const fields = ATTRIBUTE_TABLE.map((a) => ({
    kind: 'field',
    name: a.property,
    type: { text: typeText(a) },
    ...(defaultText(a) === undefined ? {} : { default: defaultText(a) }),
    attribute: a.attribute,
    description: a.description,
  }));
  const members = [
    ...fields,
    { kind: 'field', name: 'state', readonly: true, type: { text: "'compiling' | 'ready' | 'error' | undefined" }, description: 'Where the view stands; also the data-state attribute.' },
    { kind: 'field', name: 'renderer', readonly: true, type: { text: 'BlackHole | null' }, description: 'The createBlackHole() handle inside, once connected.' },
    { kind: 'method', name: 'play', return: { type: { text: 'void' } }, description: 'Runs the camera along its motion’s path; a drag or a new motion pauses it.' },
    { kind: 'method', name: 'pause', return: { type: { text: 'void' } }, description: 'Stops the clock; the camera stays where it is.' },
    { kind: 'field', name: 'playing', readonly: true, type: { text: 'boolean' }, description: 'Whether play() is running.' },
    {
      kind: 'method',
      name: 'toBlob',
      parameters: [
        { name: 'type', optional: true, type: { text: 'string' }, description: "Image type, default 'image/png'." },
        { name: 'quality', optional: true, type: { text: 'number' }, description: 'For lossy types.' },
      ],
      return: { type: { text: 'Promise<Blob>' } },
      description: 'The current frame as an image, at full resolution (never the half-resolution motion frame).',
    },
  ];
  return {
    schemaVersion: '2.0.0',
    readme: 'README.md',
    modules: [
      {
        kind: 'javascript-module',
        path: MODULE,
        declarations: [
          {
            kind: 'class',
            name: 'BlackHoleView',
            tagName: 'black-hole-view',
            customElement: true,
            superclass: { name: 'HTMLElement' },
            description: 'A live black hole rendered with WebGL2, sized by CSS. Plain wheel and vertical swipes scroll the page; Ctrl/⌘ + wheel or a pinch zooms; a drag orbits.',
            attributes,
            members,
            events: ELEMENT_EVENTS.map((e) => ({ name: e.name, type: { text: e.type }, description: e.description })),
            cssParts: ELEMENT_PARTS.map((p) => ({ name: p.name, description: p.description })),
          },
          { kind: 'function', name: 'createBlackHole', description: 'The renderer on a canvas of your own.' },
          { kind: 'function', name: 'defineBlackHoleView', description: 'Defines the element (importing the module already has).' },
        ],
        exports: [
          { kind: 'custom-element-definition', name: 'black-hole-view', declaration: { name: 'BlackHoleView', module: MODULE } },
          { kind: 'js', name: 'createBlackHole', declaration: { name: 'createBlackHole', module: MODULE } },
          { kind: 'js', name: 'defineBlackHoleView', declaration: { name: 'defineBlackHoleView', module: MODULE } },
        ],
      },
    ],
  };
}

export const manifestText = () => `${JSON.stringify(buildManifest(), null, 2)}\n`;

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  fs.writeFileSync(path.join(ROOT, 'custom-elements.json'), manifestText());
  console.log('wrote custom-elements.json');
}
