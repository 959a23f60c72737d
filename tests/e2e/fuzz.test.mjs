// Random input in a real browser: a few thousand slider moves, typed values (valid, out of
// range, junk), selects and toggles. Fails on any console error or page error, on any NaN or
// Infinity shown, and if the page stops responding. Seeded: FUZZ_SEED=… reproduces a run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws } from './harness.mjs';

const N_ACTIONS = Number(process.env.FUZZ_ACTIONS ?? 2000);
const SEED = Number(process.env.FUZZ_SEED ?? 20261212);

function mulberry32(a) {
  return () => {
    a |= 0; a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

test(`fuzz: ${N_ACTIONS} random changes (seed ${SEED})`, { timeout: 15 * 60 * 1000 }, async () => {
  const rnd = mulberry32(SEED);
  const pick = (xs) => xs[Math.floor(rnd() * xs.length)];
  const { page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(server.url);
    await waitForDraws(page, '#bump-tire-force');
    const junk = ['abc', '', '-1', '1e400', 'NaN', '-0', '1e-300', '99999999', ' 12 ', '0x10', '∞', '1,5'];
    for (let i = 0; i < N_ACTIONS; i++) {
      const kind = rnd();
      if (kind < 0.7) {
        // A slider to a random position within its range (what dragging does).
        const id = await page.evaluate((r) => {
          const s = [...document.querySelectorAll('input[type=range]')];
          const el = s[Math.floor(r * s.length)];
          return el.id;
        }, rnd());
        const { min, max, step } = await page.locator(`#${id}`).evaluate((el) => ({ min: +el.min, max: +el.max, step: +el.step }));
        const v = min + Math.round((rnd() * (max - min)) / step) * step;
        await page.locator(`#${id}`).fill(String(+v.toFixed(6)));
      } else if (kind < 0.85) {
        // Type into a number box: sometimes in range, sometimes junk.
        const key = await page.evaluate((r) => {
          const s = [...document.querySelectorAll('input.param-number')];
          return s[Math.floor(r * s.length)].dataset.key;
        }, rnd());
        const box = page.locator(`input.param-number[data-key="${key}"]`);
        const text = rnd() < 0.5 ? pick(junk) : String(+(rnd() * 1000).toFixed(3));
        await box.evaluate((el, t) => {
          el.value = t;
          el.dispatchEvent(new Event('change', { bubbles: true }));
        }, text);
      } else if (kind < 0.95) {
        const sel = pick(['#shape', '#frf-output', '#frf-quantity', '#frf-unit', '#preset']);
        const values = await page.locator(`${sel} option:not([disabled])`).evaluateAll((os) => os.map((o) => o.value));
        await page.locator(sel).selectOption(pick(values));
      } else {
        const target = pick(['#asymmetric', '#frf-xlog', '#frf-ylog', '#report-view', '#pin', '#unpin', '#reset']);
        const loc = page.locator(target);
        if (await loc.count()) await loc.click();
      }
      if (i % 50 === 49) {
        const text = await page.evaluate(() => document.body.innerText);
        assert.doesNotMatch(text, /\bNaN\b|Infinity|\binf\b/, `NaN or infinity on screen after ${i + 1} actions`);
        assert.equal(await page.locator('#panic-banner').count(), 0, 'no panic');
        assert.deepEqual(errors, [], `console errors after ${i + 1} actions`);
      }
    }
    // Still alive: a slider move still redraws.
    const n = await page.locator('#frf-chart').evaluate((c) => Number(c.dataset.draws));
    await page.locator('#param-ms').fill('300');
    await waitForDraws(page, '#frf-chart', n + 1);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
