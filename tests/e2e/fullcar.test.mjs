// The full car on the page: its own bundle (model=full-car), the CLI's numbers (the seven
// modes, the warp stiffness, the random road's roll with the coherence), the road input and the
// bump's side moving the charts, the bars stiffening roll, the link, the downloads' keys, a bad
// link value named; axe finds nothing at either width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';
import { serveDist, launch, waitForDraws, screenshot, axe, longTasks, pageNow, ROOT } from './harness.mjs';

let server;
let qcar;
before(async () => {
  server = await serveDist();
  execFileSync('cargo', ['build', '-q', '--locked', '-p', 'qcar-cli'], { cwd: ROOT, stdio: 'inherit' });
  qcar = (...args) => JSON.parse(execFileSync(join(ROOT, 'target', 'debug', 'qcar'), args, { cwd: ROOT, encoding: 'utf8' }));
});
after(async () => { await server?.close(); });

const grab = async (page, sel) => {
  const [d] = await Promise.all([page.waitForEvent('download'), page.locator(sel).click()]);
  return { name: d.suggestedFilename(), text: await readFile(await d.path(), 'utf8') };
};
const number = (s) => Number(s.replace(/[^0-9.eE+-].*$/, ''));
const cells = (page, table) => page.locator(`${table} tbody tr`).evaluateAll((trs) =>
  trs.map((tr) => [...tr.querySelectorAll('th, td')].map((c) => c.innerText.trim())));

test('the full car: the CLI\'s modes, road inputs, a one-sided bump, the coherence, the link', async () => {
  const modal = qcar('full-car', 'modal', '--json');
  const random = qcar('full-car', 'random', '--json', '--coherence', 'independent', '--speed', '10');
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=full-car`);
    await waitForDraws(page, '#fc-frf-chart');
    assert.equal(await page.locator('#model-switch a[aria-current]').innerText(), 'Full car');
    assert.deepEqual(await page.locator('#panel-index a').evaluateAll((as) => as.map((a) => a.dataset.panel)), ['modes', 'frf', 'bump', 'random', 'bars']);
    // Seven modes, the CLI's frequencies to the shown digits, the warp stiffness.
    const rows = await cells(page, '#fc-modal-table');
    assert.equal(rows.length, 7);
    for (const [i, m] of modal.undamped.entries()) {
      assert.ok(rows[i][0].startsWith(m.label), `${rows[i][0]} vs ${m.label}`);
      assert.equal(number(rows[i][1]), Number(m.freq_hz.toPrecision(4)), m.label);
    }
    assert.match(await page.locator('#fc-warp').innerText(), new RegExp(`Warp stiffness ${Number(modal.warp_stiffness_n_per_m.toPrecision(4))}`));
    // Anti-phase: roll, and the note says so; the link carries it.
    await page.locator('#fc-frf-input').selectOption('anti-phase');
    await page.waitForFunction(() => /roll the car/.test(document.getElementById('fc-frf-note')?.innerText ?? ''));
    await page.waitForFunction(() => new URLSearchParams(location.search).get('input') === 'anti-phase');
    // A bar stiffens roll: the roll mode's frequency rises.
    const rollHz = async () => number((await cells(page, '#fc-modal-table')).find((r) => r[0].startsWith('roll'))[1]);
    const before = await rollHz();
    await page.locator('.param-number[data-key="arb-front"]').fill('30000');
    await page.locator('.param-number[data-key="arb-front"]').press('Enter');
    await page.waitForFunction((b) => {
      const r = [...document.querySelectorAll('#fc-modal-table tbody tr')].find((tr) => tr.querySelector('th').innerText.startsWith('roll'));
      return r && Number(r.querySelectorAll('td')[0].innerText) > b;
    }, before);
    // A bump under the left wheels rolls the car; both sides do not.
    await page.locator('#side').selectOption('left');
    await page.locator('#fc-bump-table').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => Number(document.querySelector('#fc-bump-table [data-q="peak-roll"]')?.innerText) > 1);
    await page.waitForFunction(() => new URLSearchParams(location.search).get('side') === 'left');
    // The random road: independent tracks, the CLI's roll at the default car.
    await page.locator('.param-number[data-key="arb-front"]').fill('0');
    await page.locator('.param-number[data-key="arb-front"]').press('Enter');
    await page.locator('#fc-coherence').selectOption('independent');
    await page.locator('#fc-random-table').scrollIntoViewIfNeeded();
    const want = (random.rms.roll_rad * 1000).toFixed(2);
    await page.waitForFunction((w) => document.querySelector('#fc-random-table [data-q="roll"]')?.innerText === w, String(Number(want)));
    await waitForDraws(page, '#fc-coherence-chart');
    // The downloads: the CLI's keys, made by the worker.
    const rj = JSON.parse((await grab(page, '#random-panel .export button[data-export="JSON"]')).text);
    assert.equal(rj.rms.coherence, 'independent');
    // The coherence chart downloads as a picture and as its curve.
    assert.deepEqual(await page.locator('#fc-coherence-export button').evaluateAll((bs) => bs.map((b) => b.dataset.export)), ['PNG', 'SVG', 'CSV']);
    const cc = await grab(page, '#fc-coherence-export button[data-export="CSV"]');
    assert.match(cc.name, /coherence-independent\.csv$/);
    const curve = cc.text.trim().split('\n');
    assert.equal(curve[0], 'wavelength_m,wavenumber_cycles_per_m,coherence');
    assert.equal(curve.length, 122);
    assert.ok(curve.slice(1).every((l) => Number(l.split(',')[2]) === 0), 'independent tracks: γ = 0 at every wavelength');
    assert.ok(['fl', 'fr', 'rl', 'rr'].every((c) => typeof rj.rms[c].travel_m === 'number'));
    const bj = JSON.parse((await grab(page, '#bump-panel .export button[data-export="JSON"]')).text);
    assert.equal(bj.road.side, 'left');
    assert.ok(bj.metrics.peak_roll_rad > 1e-3 && 'fl' in bj.metrics, Object.keys(bj.metrics).join());
    await screenshot(page, 'fullcar-1440');
    assert.deepEqual(await axe(page), [], 'axe at 1440 px');
    // A bad link value is named; the rest applies.
    await page.goto(`${server.url}?model=full-car&ix=-5&side=up&arb-rear=12000`);
    await page.locator('#notice').waitFor();
    const notice = await page.locator('#notice').innerText();
    assert.match(notice, /ix=-5/);
    assert.match(notice, /side=up: allowed both, left, right/);
    assert.equal(await page.locator('.param-number[data-key="arb-rear"]').inputValue(), '12000');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the anti-roll bars\' trade: nine cars run when asked, a point per bar, this car marked, its CSV, a changed car said', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=full-car&arb-front=12000&fold=modes,frf,bump,random`);
    // The panel is made once seen (its placeholder is replaced: scroll to whichever is there);
    // nothing runs until asked.
    await page.waitForFunction(() => {
      document.getElementById('bars-panel')?.scrollIntoView();
      return document.getElementById('fc-bars-run') !== null;
    }, null, { timeout: 60000, polling: 200 });
    assert.match(await page.locator('#fc-bars-status').innerText(), /Not run yet: 9 cars/);
    await page.locator('#fc-bars-run').click();
    await page.waitForFunction(() => document.getElementById('fc-bars-status')?.dataset.done === 'true', null, { timeout: 60000 });
    const rows = await cells(page, '#fc-bars-table');
    assert.equal(rows.length, 8);
    assert.deepEqual(rows.map((r) => r[0]), ['0', '0.25', '0.5', '0.75', '1', '1.5', '2', '3']);
    for (const r of rows) for (const c of r.slice(1)) assert.ok(Number.isFinite(number(c)), `${r}`);
    // Stiffer bars: a stiffer roll and a harsher ride at the driver's seat.
    const ride = rows.map((r) => number(r[6]));
    assert.ok(ride.every((v, i) => i === 0 || v >= ride[i - 1]), `${ride}`);
    assert.match(await page.locator('#fc-bars-words').innerText(), /This car: bars 12[ ,.]?000 \/ 0 N·m\/rad/);
    await waitForDraws(page, '#fc-bars-chart');
    const csv = await grab(page, '#fc-bars-export button:has-text("CSV")');
    assert.match(csv.name, /full-car-.*-bars\.csv$/);
    assert.equal(csv.text.trim().split('\n').length, 9);
    assert.match(csv.text, /^r,arb_front_n_m_per_rad,/);
    // Another car: the sweep stays, said to be of the car as it was, and runs again when asked.
    await page.locator('.param-number[data-key="arb-front"]').fill('5000');
    await page.locator('.param-number[data-key="arb-front"]').press('Enter');
    await page.waitForFunction(() => document.getElementById('fc-bars-status')?.dataset.stale === 'true');
    assert.match(await page.locator('#fc-bars-status').innerText(), /of the car as it was/);
    await page.locator('#fc-bars-run').click();
    await page.waitForFunction(() => document.getElementById('fc-bars-status')?.dataset.stale === 'false' && document.getElementById('fc-bars-status')?.dataset.done === 'true', null, { timeout: 60000 });
    assert.match(await page.locator('#fc-bars-words').innerText(), /This car: bars 5[ ,.]?000 \/ 0 N·m\/rad/);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the full car at a phone\'s width', async () => {
  const { page, errors, close } = await launch({ width: 360, height: 800 });
  try {
    await page.goto(`${server.url}?model=full-car`);
    await waitForDraws(page, '#fc-frf-chart');
    await screenshot(page, 'fullcar-360');
    assert.deepEqual(await axe(page), [], 'axe at 360 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('an exercise on the full car: its quantities, a hidden value out of sight, its answer checked', async () => {
  const ex = qcar('exercise', '--model', 'full-car', '--ask', 'roll-hz,peak-roll', '--side', 'left', '--hide', 'ix', '--show', 'frf,bump', '--json');
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}${ex.query}`);
    await page.locator('#exercise-panel').waitFor();
    assert.equal(await page.locator('.export button').count(), 0, 'no downloads in an exercise');
    assert.equal(await page.locator('.param-number[data-key="ix"]').count(), 0, 'Ix hidden');
    assert.deepEqual(await page.locator('.panel-slot').evaluateAll((s) => s.map((e) => e.dataset.panel)), ['frf', 'bump']);
    await page.locator('#q1-answer').fill(ex.answers['roll-hz'].toFixed(4));
    await page.locator('#q1-check').click();
    await page.waitForFunction(() => document.getElementById('q1-verdict').innerText.startsWith('✔'));
    await page.locator('#q2-answer').fill(String((ex.answers['peak-roll'] * 1.3).toFixed(2)));
    await page.locator('#q2-check').click();
    await page.waitForFunction(() => /too high/i.test(document.getElementById('q2-verdict').innerText));
    // Make an exercise from the full car's own page: its quantities.
    await page.goto(`${server.url}?model=full-car`);
    const href = await page.locator('#make-exercise').getAttribute('href');
    assert.match(href, /model=full-car&exercise=1&/);
    await page.goto(href);
    await page.locator('#author-panel').waitFor();
    const asks = await page.locator('#author-q1 option').evaluateAll((os) => os.map((o) => o.value));
    assert.ok(asks.includes('roll-hz') && asks.includes('warp-stiffness'), asks.join());
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the car drawn from its left side and from behind over a one-sided bump, as the run says', async () => {
  const left = JSON.parse(execFileSync(join(ROOT, 'target', 'debug', 'qcar'), ['full-car', 'bump', '--json', '--side', 'left'],
    { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 26 }));
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=full-car&side=left#bump-panel`);
    await waitForDraws(page, '#fc-car-side');
    await waitForDraws(page, '#fc-car-behind');
    // At each time the scrubber sets, the picture from behind shows the run's roll (its angle is
    // −φ: the picture's right side is the car's right) and the side picture the run's time.
    const rolls = [];
    const series = left.series;
    for (const t of [0, 0.1, 0.2, 0.3, 0.45, 0.6]) {
      await page.locator('#fc-time-scrubber').fill(String(t));
      await page.waitForFunction((x) => Math.abs(Number(document.querySelector('#fc-car-behind')?.dataset.t) - x) < 0.01, t);
      const at = Number(await page.locator('#fc-car-behind').getAttribute('data-t'));
      assert.equal(await page.locator('#fc-car-side').getAttribute('data-t'), at.toFixed(4));
      const k = series.t_s.findIndex((x) => x >= at - 1e-9);
      const shown = Number(await page.locator('#fc-car-behind').getAttribute('data-pitch-mrad'));
      assert.ok(Math.abs(shown + series.roll_rad[k] * 1000) < 1e-3, `t ${at}: ${shown} against −${series.roll_rad[k] * 1000}`);
      rolls.push(-shown);
    }
    assert.ok(rolls.some((r) => r > 5), `the bump under the left wheels rolls the car left side up: ${rolls.join(', ')} mrad`);
    const drawn = Number(await page.locator('#fc-car-behind').getAttribute('data-draws'));
    await page.locator('#fc-play').click();
    await waitForDraws(page, '#fc-car-behind', drawn + 5);
    await page.locator('#fc-play').click();
    await screenshot(page, 'fullcar-animation-1440');
    await page.setViewportSize({ width: 360, height: 800 });
    await page.locator('#fc-car-behind').scrollIntoViewIfNeeded();
    await screenshot(page, 'fullcar-animation-360');
    assert.deepEqual(await axe(page), [], 'axe at 360 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the two-track run: on its worker when asked, the CLI\'s numbers, stale once the car moves', async () => {
  const cli = qcar('full-car', 'random', '--json', '--class', 'B', '--coherence', 'independent', '--time-domain');
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=full-car&class=B&coherence=independent#random-panel`);
    const button = page.locator('#fc-two-track-run');
    await button.scrollIntoViewIfNeeded();
    await button.click();
    await page.locator('#fc-two-track-table').waitFor({ timeout: 60000 });
    const shown = async (q) => (await page.locator(`#fc-two-track-table [data-q="${q}"]`).innerText()).split(' (');
    const sig3 = (x) => String(Number(x.toPrecision(3)));
    const td = cli.time_domain;
    assert.deepEqual(await shown('roll'), [sig3(td.roll_rad * 1e3), `${sig3(td.linear_expectation.roll_rad * 1e3)})`]);
    assert.deepEqual(await shown('heave'), [sig3(td.heave_m * 1e3), `${sig3(td.linear_expectation.heave_m * 1e3)})`]);
    assert.equal((await shown('seat-comfort'))[0], sig3(td.seat_shocks.weighted_rms_m_s2));
    assert.equal(await page.locator('#fc-two-track-corners tbody tr').count(), 4);
    assert.ok(await button.isDisabled(), 'the run shown is of this car');
    // The car moves on: the run stays, said to be of the car as it was; the button asks again.
    await page.locator('.param-number[data-key="arb-rear"]').fill('20000');
    await page.locator('.param-number[data-key="arb-rear"]').press('Enter');
    await page.locator('#fc-two-track-stale').waitFor();
    assert.ok(!(await button.isDisabled()));
    await screenshot(page, 'fullcar-two-track-1440');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('a stiff car runs on its worker: the page answers, says so, and the next value takes over', async () => {
  // A car whose rear damper chatters on a 5 kg wheel (Cc 0, Cr 20 000 N·s/m): its bump run takes
  // seconds natively, far longer in a browser. On the page's thread it would freeze the page.
  const stiff = 'mass=209.50404860265576&ix=50000.0&iy=10.0&a=0.2&b=0.2&track-front=1.479031298813298&track-rear=2.4349819530915067&arb-front=151195.94240681484&arb-rear=227287.649700138&mu-front=341.8951538301526&ks-front=476741.6809758914&kt-front=2000000.0&ct-front=5000.0&cc-front=0.0&cr-front=12351.867107200233&knee-front=0.01&crh-front=18857.618612385366&cch-front=19819.812200760956&stop-gap-compression-front=0.5&stop-gap-rebound-front=0.001&stop-rate-front=1000.0&stop-cubic-front=0.0&knee-rear=0.01&crh-rear=125.58759122010431&cch-rear=12963.81697600489&stop-gap-compression-rear=0.14298467143624136&stop-gap-rebound-rear=0.5&stop-rate-rear=1098597.4374440021&stop-cubic-rear=0.0&mu-rear=5.0&ks-rear=1000.0&kt-rear=10000.0&ct-rear=0.0&cc-rear=0.0&cr-rear=20000.0';
  const flags = stiff.split('&').flatMap((kv) => {
    const [k, v] = kv.split('=');
    return [`--${k}`, k === 'mu-rear' ? '35' : v];
  });
  const saner = JSON.parse(execFileSync(join(ROOT, 'target', 'debug', 'qcar'), ['full-car', 'bump', '--json', ...flags],
    { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 26 }));
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=full-car&${stiff}#bump-panel`);
    await page.locator('#fc-bump-busy').waitFor({ timeout: 60000 });
    const t0 = await pageNow(page);
    // The page keeps drawing frames while the worker runs.
    const frames = await page.evaluate(() => new Promise((done) => {
      let n = 0;
      const end = performance.now() + 1000;
      const tick = () => { n += 1; if (performance.now() < end) requestAnimationFrame(tick); else done(n); };
      requestAnimationFrame(tick);
    }));
    assert.ok(frames >= 30, `${frames} frames in a second while the stiff car ran`);
    // The first car still running: no figures yet, and the note claims none.
    const note = await page.locator('#fc-bump-busy').innerText();
    assert.match(note, /Running this car: \d+ %/);
    assert.equal(await page.locator('#fc-bump-table').count(), 0);
    assert.doesNotMatch(note, /last run/);
    // A heavier rear wheel: the run under way is dropped (past its patience), the new car's lands,
    // with the CLI's numbers.
    await page.locator('.param-number[data-key="mu-rear"]').fill('35');
    await page.locator('.param-number[data-key="mu-rear"]').press('Enter');
    await page.locator('#fc-bump-table').waitFor({ timeout: 30000 });
    await page.locator('#fc-bump-busy').waitFor({ state: 'detached' });
    const peak = number(await page.locator('#fc-bump-table [data-q="peak-heave"]').innerText());
    assert.equal(peak, Number(saner.metrics.peak_heave_accel_m_s2.toFixed(2)));
    const long = await longTasks(page, t0);
    assert.ok(long.every((t) => t.ms < 200), `no task over 200 ms: ${JSON.stringify(long.slice(0, 3))}`);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
