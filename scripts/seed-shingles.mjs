// Writes tests/fixtures/seed-shingles.json: the seed tutorial's runs of eight
// words, hashed (FNV-1a), so the article test can check that no eight-word run
// of ours is the seed's without the repository holding the seed's text.
// Usage: node scripts/seed-shingles.mjs ../shared/seed/interstellar-way.txt

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { SHINGLE_WORDS, shingleHashes } from '../tests/unit/shingles.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const source = process.argv[2] ?? path.join(ROOT, '../shared/seed/interstellar-way.txt');
const hashes = [...shingleHashes(fs.readFileSync(source, 'utf8'))].sort();
fs.writeFileSync(path.join(ROOT, 'tests/fixtures/seed-shingles.json'), `${JSON.stringify({ words: SHINGLE_WORDS, hashes })}\n`);
console.log(`${hashes.length} runs of ${SHINGLE_WORDS} words`);
