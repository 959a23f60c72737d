// The half car on the page: its own bundle, chosen by the model switch (model=half-car in the
// link; the quarter car stays the default), its parameters in the URL under the CLI's flag
// names, the sliders moving the equations, the modes and flat-ride card, the frequency response
// with the wheelbase-filtering nulls moving with the speed (an axle's quarter car beside it),
// the modes drawn and animated, and the bump; a bad link value is named; the downloads carry the CLI's JSON keys; axe finds nothing at either width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { serveDist, launch, waitForDraws, screenshot, axe, SHOTS } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const query = (page) => new URL(page.url()).searchParams;
/** Clicks the download button `sel` and reads what it saves. */
const grab = async (page, sel) => {
  const [d] = await Promise.all([page.waitForEvent('download'), page.locator(sel).click()]);
  return { name: d.suggestedFilename(), text: await readFile(await d.path(), 'utf8') };
};

test('the half car: model switch, sliders, nulls that move with speed, the link, downloads', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    // The quarter car is the default page, and its switch leads to the half car.
    await page.goto(server.url);
    await page.locator('#frf-chart').waitFor();
    assert.equal(await page.locator('#model-switch a[aria-current]').innerText(), 'Quarter car');
    await page.locator('#model-switch a[data-model="half-car"]').click();
    await page.waitForFunction(() => location.search.includes('model=half-car'));
    await waitForDraws(page, '#hc-frf-chart');
    await waitForDraws(page, '#hc-bump-chart-canvas');
    assert.equal(await page.locator('#model-switch a[aria-current]').innerText(), 'Half car');
    assert.match(await page.locator('h1').innerText(), /half car/);
    // The index lists the half car's panels only.
    assert.deepEqual(await page.locator('#panel-index a').evaluateAll((as) => as.map((a) => a.dataset.panel)),
      ['equations', 'modes', 'frf', 'bump', 'random']);
    // Four modes, three of Olley's rules, M C K with the default car's numbers (M = 420 kg).
    assert.equal(await page.locator('#hc-modal-table tbody tr').count(), 4);
    assert.equal(await page.locator('#flat-ride li').count(), 3);
    assert.equal((await page.locator('#hc-mass-matrix tbody tr').first().locator('td').first().innerText()).trim(), '420');
    // Near dynamic index 1 the body modes are named by the end that moves, and the card says why.
    await page.locator('.param-number[data-key="iy"]').fill('870');
    await page.locator('.param-number[data-key="iy"]').press('Enter');
    await page.locator('#hc-end-motions').waitFor();
    assert.deepEqual(await page.locator('#hc-modal-table tbody tr').evaluateAll((rs) => rs.slice(0, 2).map((r) => r.dataset.mode)),
      ['front-end motion', 'rear-end motion']);
    assert.match(await page.locator('#flat-ride').innerText(), /front-end motion 1\.06 Hz .*−Iy\/M = -2\.071 m²/s);
    assert.match(await page.locator('#flat-ride li[data-rule="bounce_near_pitch"]').innerText(), /1\.16 \(limit 1\.2: kept\)/);
    await page.locator('.param-number[data-key="iy"]').fill('550');
    await page.locator('.param-number[data-key="iy"]').press('Enter');
    await page.waitForFunction(() => !document.querySelector('#hc-end-motions'));

    // The speed moves the nulls: heave's first at V/2L.
    const nulls = async () => page.locator('#hc-nulls').innerText();
    const before = await nulls();
    await page.locator('.param-number[data-key="speed"]').fill('108');
    await page.locator('.param-number[data-key="speed"]').press('Enter');
    await page.waitForFunction((b) => document.querySelector('#hc-nulls')?.innerText !== b, before);
    const l = 1.4 + 1.47;
    const first = Number((await nulls()).match(/heave nulls \(f = \(2k \+ 1\) V\/2L\): ([0-9.]+)/)[1]);
    assert.ok(Math.abs(first - 30 / (2 * l)) < 0.006, `the first heave null at 108 km/h: ${first} Hz, V/2L = ${30 / (2 * l)}`);
    await page.waitForFunction(() => new URLSearchParams(location.search).get('speed') === '30');

    // A car slider: the front spring, in the URL under the CLI's flag name; the mass matrix's
    // neighbour K changes, the rear stays.
    const k00 = async () => (await page.locator('#hc-stiffness-matrix tbody tr').first().locator('td').first().innerText()).trim();
    const kBefore = await k00();
    await page.locator('.param-number[data-key="ks-front"]').fill('30000');
    await page.locator('.param-number[data-key="ks-front"]').press('Enter');
    await page.waitForFunction((k) => {
      const td = document.querySelector('#hc-stiffness-matrix tbody tr td');
      return td && td.innerText.trim() !== k;
    }, kBefore);
    await page.waitForFunction(() => new URLSearchParams(location.search).get('ks-front') === '30000');
    // Every value is written (a link means the same car after a default changes): the rear as it was.
    assert.equal(query(page).get('ks-rear'), await page.locator('.param-number[data-key="ks-rear"]').inputValue(), 'the rear is unchanged');
    // Rear same as front: one group edits both.
    await page.locator('#rear-same').check();
    assert.equal(await page.locator('#axle-rear').count(), 0);
    await page.locator('.param-number[data-key="cr-front"]').fill('2000');
    await page.locator('.param-number[data-key="cr-front"]').press('Enter');
    await page.waitForFunction(() => {
      const q = new URLSearchParams(location.search);
      return q.get('cr-front') === '2000' && q.get('cr-rear') === '2000' && q.get('rear-same') === '1';
    });

    // The animation: the body pitches nose up as the front wheel climbs the bump, nose down as
    // the rear does; play advances the picture.
    await page.locator('#bump-panel').scrollIntoViewIfNeeded();
    await waitForDraws(page, '#hc-car-chart');
    const pitches = [];
    for (const t of [0, 0.04, 0.08, 0.12, 0.16, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6]) {
      await page.locator('#hc-time-scrubber').fill(String(t));
      await page.waitForFunction((x) => Math.abs(Number(document.querySelector('#hc-car-chart')?.dataset.t) - x) < 0.01, t);
      pitches.push(Number(await page.locator('#hc-car-chart').getAttribute('data-pitch-mrad')));
    }
    const up = pitches.findIndex((p) => p > 5);
    const down = pitches.findIndex((p) => p < -5);
    assert.ok(up >= 0 && down > up, `nose up first, then down: ${pitches.join(', ')} mrad`);
    const shown = Number(await page.locator('#hc-car-chart').getAttribute('data-draws'));
    await page.locator('#hc-play').click();
    await waitForDraws(page, '#hc-car-chart', shown + 5);
    await page.locator('#hc-play').click();

    // Outputs and charts from the selects.
    await page.locator('#hc-frf-output').selectOption('pitch');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('frf') === 'pitch');
    await page.locator('#hc-bump-chart').selectOption('pitch');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('chart') === 'pitch');

    // The random road: the seat's comfort follows the class (class D: a road four times rougher
    // in spectrum than C, twice the RMS of every output: the linear model scales).
    await page.locator('#random-panel').scrollIntoViewIfNeeded();
    await page.locator('#hc-random-body').waitFor();
    const aw = async () => Number((await page.locator('#hc-random-body td[data-q="seat-aw"]').innerText()).split(' ')[0]);
    const awC = await aw();
    await page.locator('#hc-random-class').selectOption('D');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('class') === 'D');
    await page.waitForFunction((c) => Number(document.querySelector('#hc-random-body td[data-q="seat-aw"]')?.innerText.split(' ')[0]) !== c, awC);
    const ratio = (await aw()) / awC;
    assert.ok(Math.abs(ratio - 2) < 0.01, `class D over class C: ${ratio}`);

    // Downloads: the frequency response's JSON with the CLI's keys, the bump's CSV.
    const frf = await grab(page, '#hc-frf-export button[data-export="JSON"]');
    const json = JSON.parse(frf.text);
    assert.ok(json.parameters && json.parameters.mass === 420, Object.keys(json).join(','));
    const csv = await grab(page, '#hc-bump-export button[data-export="CSV"]');
    assert.match(csv.text.split('\n')[0], /^t_s,/);
    assert.ok(csv.text.trim().split('\n').length > 100);

    // The link restores the page.
    const link = page.url();
    await page.goto('about:blank');
    await page.goto(link);
    await waitForDraws(page, '#hc-frf-chart');
    assert.equal(await page.locator('#hc-frf-output').inputValue(), 'pitch');
    assert.equal(await page.locator('.param-number[data-key="cr-front"]').inputValue(), '2000');

    await screenshot(page, 'half-car-1440');
    assert.deepEqual(await axe(page), [], 'axe at 1440 px');
    await page.setViewportSize({ width: 360, height: 800 });
    await page.locator('#frf-panel').scrollIntoViewIfNeeded();
    await screenshot(page, 'half-car-360');
    await page.setViewportSize({ width: 390, height: 844 });
    assert.deepEqual(await axe(page), [], 'axe at 390 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test("the half car: an axle's quarter car beside its output, in the link; the modes animated", async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car&frf=body_accel_front`);
    await waitForDraws(page, '#hc-frf-chart');
    const draws = Number(await page.locator('#hc-frf-chart').getAttribute('data-draws'));
    await page.locator('#hc-quarter-overlay').check();
    await waitForDraws(page, '#hc-frf-chart', draws + 1);
    await page.waitForFunction(() => new URLSearchParams(location.search).get('quarter') === '1');
    // Heave has no quarter car: no switch for it.
    await page.locator('#hc-frf-output').selectOption('heave');
    await page.waitForFunction(() => !document.querySelector('#hc-quarter-overlay'));
    // A pinned car: drawn dashed beside the edited one on the response and over the bump, and
    // carried by the link under b.
    await page.locator('#pin').click();
    await page.locator('.param-number[data-key="ks-front"]').fill('30000');
    await page.locator('.param-number[data-key="ks-front"]').press('Enter');
    await page.waitForFunction(() => {
      const q = new URLSearchParams(location.search);
      return q.get('b.mass') !== null && q.get('b.ks-front') !== q.get('ks-front') && q.get('ks-front') === '30000';
    });
    assert.match((await grab(page, '#hc-frf-export button[data-export="SVG"]')).text, /\(baseline\)/, 'the response draws the baseline');
    await page.locator('#bump-panel').scrollIntoViewIfNeeded();
    await waitForDraws(page, '#hc-bump-chart-canvas');
    assert.match((await grab(page, '#hc-bump-export button[data-export="SVG"]')).text, /\(baseline\)/, 'the bump draws the baseline');
    await page.locator('#unpin').click();
    await page.waitForFunction(() => new URLSearchParams(location.search).get('b.mass') === null);
    // The front axle's stops, folded at first: on, their gap in the link, the rear without them.
    await page.locator('#axle-front details.nonlinear summary').click();
    await page.locator('#bump-stops-front').check();
    await page.locator('.param-number[data-key="stop-gap-compression-front"]').waitFor();
    await page.waitForFunction(() => new URLSearchParams(location.search).get('stop-gap-compression-front') !== null);
    assert.equal(await page.locator('.param-number[data-key="stop-gap-compression-rear"]').count(), 0);
    // The modes drawn: pitch at its largest, then animated (the pitch changes sign), stopped.
    await page.locator('#modes-panel').scrollIntoViewIfNeeded();
    const pitchIndex = await page.locator('#hc-mode-choice option').evaluateAll((os) => os.findIndex((o) => o.textContent === 'pitch'));
    assert.ok(pitchIndex >= 0, 'a pitch mode');
    await page.locator('#hc-mode-choice').selectOption(String(pitchIndex));
    await waitForDraws(page, '#hc-mode-chart');
    const still = Number(await page.locator('#hc-mode-chart').getAttribute('data-pitch-mrad'));
    assert.ok(Math.abs(still) > 5, `the pitch mode pitches: ${still} mrad`);
    await page.locator('#hc-animate-modes').click();
    await page.waitForFunction((p) => Number(document.querySelector('#hc-mode-chart')?.dataset.pitchMrad) * p < 0, still, { timeout: 10000 });
    await page.locator('#hc-animate-modes').click();
    await page.locator('#modes-panel').screenshot({ path: join(SHOTS, 'half-car-modes-1440.png') });
    assert.deepEqual(await axe(page), [], 'axe at 1440 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the half car embedded: one panel with the controls its link lists; the embed code from the page', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car&embed=frf&controls=speed,ks-front&frf=pitch`);
    await waitForDraws(page, '#hc-frf-chart');
    assert.deepEqual(await page.locator('.param-number').evaluateAll((xs) => xs.map((x) => x.dataset.key)), ['ks-front', 'speed']);
    assert.equal(await page.locator('#preset').count(), 0, 'no preset in an embed');
    assert.equal(await page.locator('.panel-slot').count(), 1, 'one panel');
    assert.deepEqual(await axe(page), [], 'axe on the embed');
    // The whole page writes the code: the panel, its controls and the car as it is.
    await page.goto(`${server.url}?model=half-car&ks-rear=25000`);
    await waitForDraws(page, '#hc-frf-chart');
    await page.locator('#embed-code summary').click();
    await page.locator('#embed-panel').selectOption('bump');
    await page.locator('#embed-controls').fill('speed, height');
    await page.locator('#embed-controls').press('Tab');
    await page.locator('#copy-embed').click();
    const code = await page.locator('#embed-snippet').inputValue();
    for (const needle of ['<iframe src="', 'model=half-car', 'ks-rear=25000', 'embed=bump&amp;controls=speed%2Cheight', 'qcar-lab:height']) {
      assert.ok(code.includes(needle), `${needle} in ${code}`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('a bad half-car link names the field and its range, and the page still works', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car&ks-front=-3&mass=NaN&frf=bogus`);
    await waitForDraws(page, '#hc-frf-chart');
    const notice = await page.locator('#notice').innerText();
    for (const needle of ['ks-front', 'mass', 'frf']) assert.ok(notice.includes(needle), `${needle} in ${notice}`);
    assert.equal(await page.locator('.param-number[data-key="mass"]').inputValue(), '420', 'the default kept');
    // A value out of range typed in: named, the last good car kept.
    await page.locator('.param-number[data-key="iy"]').fill('1');
    await page.locator('.param-number[data-key="iy"]').press('Enter');
    await page.waitForFunction(() => /iy/.test(document.querySelector('#notice')?.innerText ?? ''));
    assert.equal(await page.locator('body').evaluate((b) => /NaN/.test(b.innerText)), false, 'no NaN shown');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the half car rides a synthesised road in the worker: the nonlinear run beside the linear one', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car`);
    await page.locator('#run-hc-random').scrollIntoViewIfNeeded();
    await page.locator('#run-hc-random').click();
    await page.locator('#hc-random-run').waitFor({ timeout: 60000 });
    // The command line's run of the default car (qcar half-car random --time-domain: class C,
    // 10 m/s, seed 1): front body 1.440 m/s² (linear 1.434), rear travel 7.811 mm, heave 0.8140.
    const cell = (q, axle) => page.locator(`#hc-random-run td[data-q="${q}"][data-axle="${axle}"]`).innerText();
    assert.equal(await cell('accel', 'front'), '1.44 (1.43)');
    assert.equal(await cell('travel', 'rear'), '7.81 (7.91)');
    assert.match(await page.locator('#hc-random-run-body').innerText(), /heave acceleration 0\.814 m\/s²/);
    // A slider moved: the run stays, marked.
    const mass = page.locator('input.param-number[data-key="mass"]');
    await mass.fill('500');
    await mass.press('Enter');
    await page.locator('#hc-random-stale').waitFor();
    await screenshot(page, 'halfcar-random-run-1440');
    assert.equal(await page.locator('body').evaluate((b) => /NaN/.test(b.innerText)), false, 'no NaN shown');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the half car swept over speed in the worker: the motion the bump leaves, the null speeds marked', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car`);
    await page.locator('#hc-sweep-run').scrollIntoViewIfNeeded();
    await page.locator('#hc-sweep-run').click();
    await page.locator('#hc-sweep-status[data-done="true"]').waitFor({ state: 'attached', timeout: 60000 });
    await waitForDraws(page, '#hc-sweep-chart');
    // qcar half-car sweep's null speeds for Jazar's car: bounce 23.0 and 7.7 km/h, pitch 15.1 and 7.6.
    assert.match(await page.locator('#hc-sweep-nulls').innerText(), /bounce .*: 23 km\/h, 7\.7 km\/h; pitch .*: 15\.1 km\/h, 7\.6 km\/h/);
    const labels = await page.locator('#hc-sweep-export button').evaluateAll((bs) => bs.map((b) => b.dataset.export));
    assert.deepEqual(labels, ['PNG', 'SVG', 'CSV', 'JSON']);
    const csv = await grab(page, '#hc-sweep-export [data-export="CSV"]');
    const rows = csv.text.trim().split('\n');
    assert.equal(rows[0], 'speed_m_per_s,peak_heave_accel_m_s2,peak_pitch_accel_rad_s2,residual_heave_m,residual_pitch_rad');
    assert.equal(rows.length, 1 + 77);
    // The heave left is least near the bounce null (23 km/h): 21 mm, as the command line's.
    const at = rows.slice(1).map((r) => r.split(',').map(Number)).filter((r) => r[0] * 3.6 > 15 && r[0] * 3.6 < 35);
    const least = at.reduce((a, b) => (b[3] < a[3] ? b : a));
    assert.ok(Math.abs(least[0] * 3.6 - 23.4) < 0.1 && Math.abs(least[3] - 0.02147) < 5e-5, `${least}`);
    // A slider moved: the sweep stays, said to be stale.
    const mass = page.locator('input.param-number[data-key="mass"]');
    await mass.fill('500');
    await mass.press('Enter');
    await page.waitForFunction(() => /run it again/.test(document.querySelector('#hc-sweep-status')?.innerText ?? ''));
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test("the half car's pinned car: a second column in the modes and random-road tables", async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car`);
    await page.locator('#hc-modal-table').waitFor();
    assert.equal(await page.locator('#hc-modal-table td[data-q="f-baseline"]').count(), 0, 'nothing pinned, no column');
    await page.locator('#pin').click();
    const mass = page.locator('input.param-number[data-key="mass"]');
    await mass.fill('500');
    await mass.press('Enter');
    // The pinned bounce stays at the default car's 1.113 Hz while the heavier body's drops.
    const bounce = (q) => page.locator(`#hc-modal-table tr[data-mode="bounce"] td[data-q="${q}"]`).innerText();
    await page.waitForFunction(() => document.querySelector('#hc-modal-table tr[data-mode="bounce"] td[data-q="f-baseline"]'));
    assert.equal(await bounce('f-baseline'), '1.113');
    assert.ok(Number(await bounce('f')) < 1.113, `the heavier body bounces slower: ${await bounce('f')}`);
    await page.locator('#random-panel').scrollIntoViewIfNeeded();
    await page.locator('#hc-random-axles td[data-q="travel-baseline"][data-axle="front"]').waitFor();
    const seat = await page.locator('#hc-random-body td[data-q="seat-aw-baseline"]').innerText();
    assert.match(seat, /^0\.\d+ m\/s²/);
    await screenshot(page, 'halfcar-baseline-tables-1440');
    assert.deepEqual(await axe(page), [], 'axe with the pinned columns');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
