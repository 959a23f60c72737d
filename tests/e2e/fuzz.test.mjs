// Random input in a real browser, to every control: sliders (car, road, two-stage damper,
// stops, the time scrubber, the exaggeration), typed values (valid, out of range, junk), every
// select (shape, FRF view, preset, road class, playback speed, embed panel), every toggle and
// button (damper modes, two-stage, stops, FRF axes, report view, pin/unpin, reset, play/step,
// mode animation, random-road run and cancel, copy link and embed code), the seed boxes, the
// real-road panel (its menus, buttons, the ride's start, and profile files good and bad), and
// random URL loads. Fails on any console error or page error, on any NaN or Infinity shown, a
// panic banner, or a page that stops responding. Seeded: FUZZ_SEED=… reproduces a run;
// FUZZ_ACTIONS=10000 (./scripts/bench.sh) for the long run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws } from './harness.mjs';

const N_ACTIONS = Number(process.env.FUZZ_ACTIONS ?? 1500);
const SEED = Number(process.env.FUZZ_SEED ?? 20261212);

function mulberry32(a) {
  return () => {
    a |= 0; a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A random slider moved to a random position within its range (what dragging does). */
async function moveSlider(page, rnd) {
  const id = await page.evaluate((r) => {
    const s = [...document.querySelectorAll('input[type=range]')];
    return s.length ? s[Math.floor(r * s.length)].id : null;
  }, rnd());
  if (!id) return;
  const { min, max, step } = await page.locator(`#${id}`).evaluate((el) => ({ min: +el.min, max: +el.max, step: +el.step }));
  const v = min + Math.round((rnd() * (max - min)) / step) * step;
  await page.locator(`#${id}`).fill(String(+v.toFixed(6)));
}

/** Text typed into a random number box and committed: sometimes in range, sometimes junk. */
async function typeNumber(page, rnd, junk) {
  const key = await page.evaluate((r) => {
    const s = [...document.querySelectorAll('input.param-number')];
    return s.length ? s[Math.floor(r * s.length)].dataset.key : null;
  }, rnd());
  if (!key) return;
  const text = rnd() < 0.5 ? junk[Math.floor(rnd() * junk.length)] : String(+(rnd() * 1000).toFixed(3));
  await page.locator(`input.param-number[data-key="${key}"]`).evaluate((el, t) => {
    el.value = t;
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }, text);
}

/** No NaN or infinity on screen, no panic banner, no console error after `n` actions. */
async function checkScreen(page, errors, n) {
  // The notices (role=alert) quote the bad input they name ("predict \"NaN\": …"): a NaN the
  // fuzz typed, not one the page computed, so they are left out of the scan.
  const text = await page.evaluate(() => {
    let t = document.body.innerText;
    for (const a of document.querySelectorAll('[role=alert]')) t = t.split(a.innerText).join('');
    return t;
  });
  assert.doesNotMatch(text, /\bNaN\b|Infinity|\binf\b/, `NaN or infinity on screen after ${n} actions`);
  assert.equal(await page.locator('#panic-banner').count(), 0, 'no panic');
  assert.deepEqual(errors, [], `console errors after ${n} actions`);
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
        await moveSlider(page, rnd);
      } else if (kind < 0.85) {
        await typeNumber(page, rnd, junk);
      } else if (kind < 0.92) {
        const sel = pick(['#shape', '#frf-output', '#frf-quantity', '#frf-unit', '#preset', '#random-class', '#play-speed', '#embed-panel',
          '#synthetic-class', '#synthetic-length', '#iri-segment', '#ride-length', '#ride-channel', '#profile-unit', '#ride-play-speed']);
        const values = await page.locator(`${sel} option:not([disabled])`).evaluateAll((os) => os.map((o) => o.value));
        if (values.length && (await page.locator(sel).isVisible())) await page.locator(sel).selectOption(pick(values));
      } else if (kind < 0.985) {
        const target = pick([
          '#asymmetric', '#two-stage', '#bump-stops', '#frf-xlog', '#frf-ylog', '#report-view', '#pin', '#unpin',
          '#reset', '#play', '#step-back', '#step-fwd', '#animate-modes', '#run-random', '#cancel-random',
          '#copy-link', '#embed-code summary', '#copy-embed', '#synthetic-generate', '#ride-play', '#ride-step-back', '#ride-step-fwd',
        ]);
        const loc = page.locator(target);
        if ((await loc.count()) && (await loc.isVisible()) && (await loc.isEnabled())) await loc.click();
      } else if (kind < 0.988) {
        // A profile file: good, junk, truncated, binary, or an ERD that lies about its size.
        const n = 20 + Math.floor(rnd() * 300);
        const dx = pick([0.01, 0.05, 0.1, 0.25, 0.3048, 2]);
        const rows = Array.from({ length: n }, (_, k) => `${(k * dx).toFixed(4)},${(rnd() * 40 - 20).toFixed(3)}`);
        if (rnd() < 0.3) rows[Math.floor(rnd() * n)] = `${pick(junk)},${pick(junk)}`;
        const files = [
          `distance_m,${pick(['z_mm', 'left (mm)', 'z [ft]', 'z (furlong)', 'z'])}\n${rows.join('\n')}\n`,
          `ERDFILEV2.00\n 1, ${Math.floor(rnd() * 2 * n)}, -1, 1, 5, ${dx}, -1,\nUNITSNAMmm\nEND\n${rows.map((r) => r.split(',')[1]).join('\n')}\n`,
          pick(junk),
          String.fromCharCode(...Array.from({ length: 200 }, () => Math.floor(rnd() * 256))),
          rows.slice(0, Math.floor(rnd() * n)).join('\n'),
        ];
        await page.locator('#profile-file').setInputFiles({ name: 'fuzz.csv', mimeType: 'text/plain', buffer: Buffer.from(pick(files)) });
      } else if (kind < 0.993) {
        const text = rnd() < 0.5 ? pick(junk) : String(Math.floor(rnd() * 1e6));
        await page.locator(pick(['#random-seed', '#synthetic-seed', '#ride-from'])).evaluate((el, t) => {
          el.value = t;
          el.dispatchEvent(new Event('change', { bubbles: true }));
        }, text);
      } else {
        // A random link: known keys with good and bad values, unknown keys, junk.
        const keys = ['ms', 'mu', 'ks', 'kt', 'ct', 'cc', 'cr', 'crh', 'cch', 'knee', 'stop-gap-compression', 'stop-gap-rebound',
          'stop-rate', 'stop-cubic', 'height', 'length', 'speed', 'duration', 'shape', 'asym', 'frf', 'unit', 'report', 'class',
          'seed', 'b.ms', 'b.x', 'embed', 'controls', 'zz'];
        const parts = [];
        for (let k = 0; k < 1 + Math.floor(rnd() * 6); k++) {
          const v = rnd() < 0.4 ? pick(junk) : String(+(rnd() * 1000).toFixed(3));
          parts.push(`${encodeURIComponent(pick(keys))}=${encodeURIComponent(v)}`);
        }
        await page.goto(`${server.url}?${parts.join('&')}`);
        await page.locator('canvas.chart').first().waitFor();
        if (await page.locator('.layout.embed').count()) {
          // An embed has fewer controls: back to the whole page for what follows.
          await page.goto(server.url);
          await page.locator('canvas.chart').first().waitFor();
        }
      }
      if (i % 50 === 49) await checkScreen(page, errors, i + 1);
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

// The half car's and the control page's controls, the same way (their own bundles): sliders,
// typed values, selects, toggles and random links with their keys. FUZZ_PAGE_ACTIONS per page
// (10 000 in ./scripts/bench.sh).
const N_PAGE = Number(process.env.FUZZ_PAGE_ACTIONS ?? 500);
const PAGES = {
  'half-car': {
    chart: '#hc-frf-chart',
    selects: ['#preset', '#hc-frf-output', '#hc-bump-chart', '#hc-random-class'],
    toggles: ['#rear-same', '#copy-link', '#fold-params'],
    keys: ['mass', 'iy', 'a', 'b', 'ks-front', 'cr-rear', 'mu-rear', 'kt-front', 'speed', 'seat', 'height', 'length', 'duration',
      'frf', 'chart', 'class', 'rear-same', 'embed', 'knee-front', 'zz'],
  },
  control: {
    chart: '#control-frf-chart',
    selects: ['#control-law', '#control-class', '#control-frf-output'],
    toggles: ['#copy-link', '#fold-params'],
    keys: ['ms', 'mu', 'ks', 'kt', 'ct', 'cs', 'control', 'c-sky', 'c-ground', 'hybrid-alpha', 'lqr-travel-weight',
      'lqr-tire-weight', 'lqr-force-weight', 'frf', 'class', 'speed', 'zz'],
  },
  seat: {
    chart: '#seat-frf-chart',
    selects: ['#preset', '#occupant', '#shape', '#seat-frf-view', '#seat-bump-chart', '#seat-random-class'],
    toggles: ['#seat-stops', '#bump-stops', '#two-stage', '#copy-link', '#fold-params'],
    keys: ['ms', 'seat-mass', 'seat-ks', 'seat-cs', 'seat-stop-gap-compression', 'occupant', 'occupant-mass', 'occupant-table',
      'shape', 'frf', 'chart', 'class', 'speed', 'b.seat-ks', 'embed', 'zz'],
  },
  'full-car': {
    chart: '#fc-frf-chart',
    selects: ['#preset', '#side', '#shape', '#fc-frf-input', '#fc-frf-view', '#fc-bump-chart', '#fc-random-class', '#fc-coherence'],
    toggles: ['#bump-stops-front', '#two-stage-rear', '#copy-link', '#fold-params'],
    keys: ['mass', 'ix', 'iy', 'a', 'b', 'track-front', 'arb-front', 'arb-rear', 'ks-front', 'cr-rear', 'side', 'seat-x', 'seat-y',
      'input', 'coherence', 'frf', 'chart', 'class', 'speed', 'b.arb-front', 'embed', 'zz'],
  },
  // An exercise (a mystery car: Ms and the damper hidden): its answer boxes too; a random link
  // is mostly a damaged exercise (the notice, the ordinary page), then back to the exercise.
  exercise: {
    home: 'model=exercise&q1=ms&tol1=5%25&q2=body-bounce-hz&q3=airborne-time&tol3=1&tries=2&predict=peak-body-accel&change=cr*2&hide=ms%2Ccc%2Ccr&hidden=bXM9MjkwJmNjPTcwMCZjcj03MDA',
    chart: '#bump-sprung-accel',
    selects: ['#predict-way'],
    answers: ['#q1-answer', '#q2-answer', '#q3-answer', '#predict-by'],
    toggles: ['#q1-check', '#q2-check', '#q3-reveal', '#q1-hint summary', '#predict-commit', '#back-to-exercise', '#fold-params'],
    keys: ['q1', 'q2', 'tol1', 'tries', 'reveal', 'hide', 'hidden', 'show', 'title', 'hint1', 'predict', 'change', 'ms', 'cs', 'speed', 'zz'],
  },
};
for (const [model, p] of Object.entries(PAGES)) {
  test(`fuzz the ${model} page: ${N_PAGE} random changes (seed ${SEED})`, { timeout: 15 * 60 * 1000 }, async () => {
    const rnd = mulberry32(SEED + model.length);
    const pick = (xs) => xs[Math.floor(rnd() * xs.length)];
    const junk = ['abc', '', '-1', '1e400', 'NaN', '-0', '1e-300', '99999999', ' 12 ', '0x10', '∞', '1,5', 'lqr', 'skyhook'];
    const { page, errors, close } = await launch({ width: 1280, height: 900 });
    const home = `${server.url}?${p.home ?? `model=${model}`}`;
    try {
      await page.goto(home);
      await waitForDraws(page, p.chart);
      for (let i = 0; i < N_PAGE; i++) {
        const kind = rnd();
        if (kind < 0.6) {
          await moveSlider(page, rnd);
        } else if (kind < 0.8) {
          await typeNumber(page, rnd, junk);
        } else if (kind < 0.9 && p.answers) {
          const box = page.locator(pick(p.answers));
          if ((await box.count()) && (await box.isVisible()) && (await box.isEnabled())) {
            await box.fill(rnd() < 0.5 ? pick(junk) : String(+(rnd() * 400).toFixed(2)));
            await box.press('Enter');
          }
        } else if (kind < 0.9) {
          const sel = pick(p.selects);
          const values = await page.locator(`${sel} option:not([disabled])`).evaluateAll((os) => os.map((o) => o.value));
          if (values.length && (await page.locator(sel).isVisible()) && (await page.locator(sel).isEnabled())) await page.locator(sel).selectOption(pick(values));
        } else if (kind < 0.97) {
          const loc = page.locator(pick(p.toggles));
          if ((await loc.count()) && (await loc.isVisible()) && (await loc.isEnabled())) await loc.click();
        } else {
          const parts = [`model=${model}`];
          for (let k = 0; k < 1 + Math.floor(rnd() * 6); k++) {
            const v = rnd() < 0.4 ? pick(junk) : String(+(rnd() * 1000).toFixed(3));
            parts.push(`${encodeURIComponent(pick(p.keys))}=${encodeURIComponent(v)}`);
          }
          await page.goto(`${server.url}?${parts.join('&')}`);
          await page.locator('canvas.chart').first().waitFor();
          if (p.home) await checkScreen(page, errors, i + 1);
          if (p.home || (await page.locator('.layout.embed').count())) {
            await page.goto(home);
            await page.locator('canvas.chart').first().waitFor();
          }
        }
        if (i % 50 === 49) await checkScreen(page, errors, i + 1);
      }
      // Still alive: a slider move still redraws.
      const n = await page.locator(p.chart).evaluate((c) => Number(c.dataset.draws));
      await page.locator('.param-number').first().evaluate((el) => {
        el.value = String(Number(el.min) + (Number(el.max) - Number(el.min)) * 0.37);
        el.dispatchEvent(new Event('change', { bubbles: true }));
      });
      await waitForDraws(page, p.chart, n + 1);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}
