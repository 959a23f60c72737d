// Compares two directories written by scripts/numbers.sh, number by number: a number differs
// when |a − b| > tol · scale, the scale being the largest magnitude of the series it belongs to
// (an array of numbers) or its own. Tolerances: 1e-9 (2e-6 for the nonlinear random-road runs,
// files named *time-domain*: their steps are chosen by error control); any other difference
// (a key, a string, a length) fails too.
//   node scripts/compare-numbers.mjs BEFORE AFTER [TOL]
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const [before, after, tolArg] = process.argv.slice(2);
if (!before || !after) {
  console.error('usage: node scripts/compare-numbers.mjs BEFORE AFTER [TOL]');
  process.exit(2);
}
const baseTol = tolArg ? Number(tolArg) : 1e-9;
// Differences listed (ALL=1: every one).
const LIMIT = process.env.ALL ? Infinity : 20;
let failures = 0;
let worst = { rel: 0, where: '' };

function compare(a, b, path, tol, scale) {
  if (typeof a === 'number' && typeof b === 'number') {
    if (Object.is(a, b)) return;
    const s = Math.max(scale ?? 0, Math.abs(a), Math.abs(b));
    const rel = s > 0 ? Math.abs(a - b) / s : Infinity;
    if (rel > worst.rel) worst = { rel, where: path };
    if (!(rel <= tol)) {
      if (failures++ < LIMIT) console.log(`${path}: ${a} → ${b} (${rel.toExponential(2)} of ${s.toExponential(3)})`);
    }
    return;
  }
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) {
      if (failures++ < LIMIT) console.log(`${path}: length ${a.length} → ${b.length}`);
      return;
    }
    const numbers = a.every((x) => typeof x === 'number');
    const s = numbers ? Math.max(...a.map(Math.abs), ...b.filter((x) => typeof x === 'number').map(Math.abs)) : undefined;
    a.forEach((x, i) => compare(x, b[i], `${path}[${i}]`, tol, s));
    return;
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
    for (const k of keys) {
      if (!(k in a) || !(k in b)) {
        if (failures++ < LIMIT) console.log(`${path}.${k}: ${k in a ? 'gone' : 'new'}`);
        continue;
      }
      compare(a[k], b[k], `${path}.${k}`, tol);
    }
    return;
  }
  if (a !== b && failures++ < LIMIT) console.log(`${path}: ${JSON.stringify(a)} → ${JSON.stringify(b)}`);
}

const files = readdirSync(before).filter((f) => f.endsWith('.json')).sort();
for (const f of files) {
  const tol = f.includes('time-domain') ? Math.max(baseTol, 2e-6) : baseTol;
  let b;
  try {
    b = JSON.parse(readFileSync(join(after, f), 'utf8'));
  } catch (e) {
    failures++;
    console.log(`${f}: missing or unreadable in ${after} (${e.message})`);
    continue;
  }
  compare(JSON.parse(readFileSync(join(before, f), 'utf8')), b, f, tol);
}
console.log(
  `${files.length} files; worst relative difference ${worst.rel.toExponential(2)} at ${worst.where || '-'}; ` +
    `${failures} beyond tolerance`,
);
process.exit(failures ? 1 : 0);
