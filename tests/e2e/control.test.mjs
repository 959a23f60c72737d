// The control page (semi-active and active suspension): its own bundle, chosen by the model
// switch (model=control); the law's frequency response against the passive car's with the
// invariant points where the car's numbers put them; the ride on a random road with what the
// actuator does; the LQR's gains; the trade-off drawn once the sliders rest; the link under the
// CLI's flag names; a semi-active damper over the bump (its force inside its fan, the link
// carrying the chart); axe at both widths.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws, screenshot, axe } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const cell = async (page, q, design) =>
  Number((await page.locator(`#control-ride-table td[data-q="${q}"][data-design="${design}"]`).innerText()).split(' ')[0]);
const setNumber = async (page, key, value) => {
  const box = page.locator(`.param-number[data-key="${key}"]`);
  await box.fill(String(value));
  await box.press('Enter');
};

test('control: the law against the passive car, the invariant points, the ride, the LQR, the trade-off', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(server.url);
    await page.locator('#model-switch a[data-model="control"]').click();
    await waitForDraws(page, '#control-frf-chart');
    assert.equal(await page.locator('#model-switch a[aria-current]').innerText(), 'Control');
    assert.deepEqual(await page.locator('#panel-index a').evaluateAll((as) => as.map((a) => a.dataset.panel)),
      ['law', 'frf', 'bump', 'random', 'tradeoff']);
    // Skyhook by default: the formula, and the invariant points from the car on the sliders.
    assert.match(await page.locator('#law-formula').innerText(), /Skyhook \(ideal\): u = −c_sky·żs/);
    const kt = Number(await page.locator('.param-number[data-key="kt"]').inputValue());
    const mu = Number(await page.locator('.param-number[data-key="mu"]').inputValue());
    const ms = Number(await page.locator('.param-number[data-key="ms"]').inputValue());
    const text = await page.locator('#invariant-points').innerText();
    const [f1, a1] = text.match(/√\(Kt\/Mu\) = ([0-9.]+) Hz, where it is Kt\/Ms = ([0-9.]+)/).slice(1).map(Number);
    assert.ok(Math.abs(f1 / (Math.sqrt(kt / mu) / (2 * Math.PI)) - 1) < 5e-4, `${f1} Hz`);
    assert.ok(Math.abs(a1 / (kt / ms) - 1) < 5e-4, `${a1}`);
    // With the report car's Ct = 200 the car misses the point; "Take Ct to 0" makes it exact.
    assert.match(text, /this car reaches \|z̈s\/z0\| = 568 \(the passive car 578\)/);
    await page.locator('#ct-zero').click();
    await page.locator('#ct-zero-note').waitFor();
    await page.waitForFunction(() => new URLSearchParams(location.search).get('ct') === '0');
    assert.match(await page.locator('#invariant-points').innerText(), /this car reaches \|z̈s\/z0\| = 750 \(the passive car 750\)/);
    await setNumber(page, 'ct', 200);
    await page.locator('#ct-zero').waitFor();
    // Skyhook rides better than the passive damper and needs power part of the time.
    const [awPassive, awSky] = [await cell(page, 'aw', 'passive'), await cell(page, 'aw', 'law')];
    assert.ok(awSky < awPassive, `skyhook aw ${awSky} < passive ${awPassive}`);
    const share = await cell(page, 'power-share', 'law');
    assert.ok(share > 0 && share < 100, `power share ${share} %`);
    await waitForDraws(page, '#tradeoff-chart');

    // The LQR: its gains, stable, and its weights in the link under the CLI's flag names.
    await page.locator('#control-law').selectOption('lqr');
    await page.locator('#lqr-gains').waitFor();
    assert.match(await page.locator('#lqr-gains').innerText(), /k1 = .* N\/m, k2 = .* N·s\/m.*stable/);
    await setNumber(page, 'lqr-tire-weight', 250000);
    await page.waitForFunction(() => {
      const q = new URLSearchParams(location.search);
      return q.get('control') === 'lqr' && q.get('lqr-tire-weight') === '250000' && q.get('model') === 'control';
    });
    // The output and the road class from their selects; the trade-off follows once they rest.
    const draws = Number(await page.locator('#tradeoff-chart').getAttribute('data-draws'));
    await page.locator('#control-class').selectOption('D');
    await waitForDraws(page, '#tradeoff-chart', draws + 1);
    await page.locator('#control-frf-output').selectOption('travel');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('frf') === 'travel');
    // The link restores the page.
    const link = page.url();
    await page.goto('about:blank');
    await page.goto(link);
    await waitForDraws(page, '#control-frf-chart');
    assert.equal(await page.locator('#control-law').inputValue(), 'lqr');
    assert.equal(await page.locator('#control-class').inputValue(), 'D');
    await screenshot(page, 'control-1440');
    assert.deepEqual(await axe(page), [], 'axe at 1440 px');
    await page.setViewportSize({ width: 390, height: 844 });
    assert.deepEqual(await axe(page), [], 'axe at 390 px');
    await page.setViewportSize({ width: 360, height: 800 });
    await page.locator('#frf-panel').scrollIntoViewIfNeeded();
    await screenshot(page, 'control-360');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('control: a semi-active damper over the bump, its force inside its fan; a bad value in a link is named', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=control&control=skyhook-on-off&c-sky=-4&class=Q`);
    await waitForDraws(page, '#control-bump-chart');
    const notice = await page.locator('#notice').innerText();
    for (const needle of ['c-sky', 'URL parameter class=Q']) assert.ok(notice.includes(needle), `${needle} in ${notice}`);
    assert.equal(await page.locator('#control-law').inputValue(), 'skyhook-on-off');
    assert.match(await page.locator('#law-formula').innerText(), /On-off skyhook \(semi-active\): u = −c·v, c = c_max while żs·v > 0/);
    // No frequency response for a switching damper: said, and the passive car's shown.
    assert.match(await page.locator('#control-frf-error').innerText(), /semi-active damper .* no linear response/);
    assert.match(await page.locator('#control-ride-semi-active').innerText(), /qcar random --control skyhook-on-off/);
    // Over the bump: it only dissipates, within its range; the chart of force against velocity in the link.
    const law = async (q) => Number(await page.locator(`#control-bump-table td[data-q="${q}"][data-design="law"]`).innerText());
    assert.ok((await law('work')) < 0, 'a damper absorbs work');
    assert.ok((await law('peak-force')) > 0 && (await law('peak-accel')) > 0);
    const draws = Number(await page.locator('#control-bump-chart').getAttribute('data-draws'));
    await page.locator('#control-bump-chart-choice').selectOption('control-fv');
    await waitForDraws(page, '#control-bump-chart', draws + 1);
    await page.waitForFunction(() => new URLSearchParams(location.search).get('bump') === 'control-fv');
    // ADD from the select, and the coefficient chart a semi-active law offers.
    await page.locator('#control-law').selectOption('add');
    await page.locator('#control-bump-chart-choice').selectOption('damper-coeff');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('control') === 'add');
    await setNumber(page, 'c-max', 1e9);
    await page.waitForFunction(() => /c-max/.test(document.querySelector('#notice')?.innerText ?? ''));
    await page.locator('#bump-panel').scrollIntoViewIfNeeded();
    await screenshot(page, 'control-semi-active-1440');
    assert.equal(await page.locator('body').evaluate((b) => /NaN/.test(b.innerText)), false, 'no NaN shown');
    assert.deepEqual(await axe(page), [], 'axe at 1440 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('control: a semi-active law rides the random road in the worker, beside the passive car', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=control&control=skyhook`);
    await page.locator('#run-control-ride').scrollIntoViewIfNeeded();
    await page.locator('#run-control-ride').click();
    await page.locator('#control-ride-run').waitFor({ timeout: 60000 });
    const cell = async (q, d) => Number(await page.locator(`#control-ride-run td[data-q="${q}"][data-design="${d}"]`).innerText());
    const [passive, law] = [await cell('aw', 'passive'), await cell('aw', 'law')];
    assert.ok(passive > 0 && law > 0, `${passive} ${law}`);
    // The CLI's figures for the report car on class C at 36 km/h, seed 1 (qcar random --control
    // skyhook): the clipped skyhook rides better than the passive damper.
    assert.ok(law < passive, `skyhook ${law} against passive ${passive}`);
    assert.match(await page.locator('#control-ride-run caption').innerText(), /class C road at 36 km\/h \(seed 1/);
    // A slider moved: the run stays, marked as the sliders' before.
    await setNumber(page, 'c-sky', 3000);
    await page.locator('#control-ride-stale').waitFor();
    await screenshot(page, 'control-ride-run-1440');
    assert.equal(await page.locator('body').evaluate((b) => /NaN/.test(b.innerText)), false, 'no NaN shown');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('control: a pinned design beside the law, an unstable groundhook named where its RMS would be, Reset', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=control`);
    await waitForDraws(page, '#control-frf-chart');
    // Pin the default skyhook, then a strong groundhook: its closed loop is unstable.
    await page.locator('#pin').click();
    await page.locator('#baseline-note').waitFor();
    await page.locator('#control-law').selectOption('groundhook-ideal');
    await setNumber(page, 'c-ground', 10000);
    await page.locator('#closed-loop[data-stable="false"]').waitFor();
    assert.match(await page.locator('#closed-loop').innerText(), /unstable: a pole at Re s = \+0\.80\d 1\/s/);
    // The ride panel (below the law's pole plot, so off screen until scrolled to: it follows then).
    await page.locator('#random-panel').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => /unstable: no RMS/.test(document.querySelector('#control-ride-table td[data-q="aw"][data-design="law"]')?.innerText ?? ''));
    assert.match(await page.locator('#control-ride-unstable').innerText(), /unstable/);
    // The pole plot shows it, its locus crossing Re s = 0; its CSV is the poles'.
    await page.locator('#law-panel').scrollIntoViewIfNeeded();
    await waitForDraws(page, '#poles-chart');
    const [poles] = await Promise.all([page.waitForEvent('download'), page.locator('#poles-export [data-export="CSV"]').click()]);
    const rows = (await (await import('node:fs/promises')).readFile(await poles.path(), 'utf8')).trim().split('\n');
    assert.equal(rows[0], 'design,branch,swept,value,re_per_s,im_rad_s');
    assert.ok(rows.some((r) => r.startsWith('groundhook-ideal,') && Number(r.split(',')[4]) > 0.8), 'the unstable pole');
    assert.ok(rows.filter((r) => r.startsWith('locus,')).length >= 40, 'the locus');
    // The pinned skyhook keeps its column in the ride and bump tables, and its place on the chart.
    assert.ok((await cell(page, 'aw', 'pinned')) > 0, 'the pinned design rides');
    await page.locator('#bump-panel').scrollIntoViewIfNeeded();
    await page.locator('#control-bump-table td[data-q="peak-accel"][data-design="pinned"]').waitFor();
    await page.waitForFunction(() => new URLSearchParams(location.search).get('b.control') === 'skyhook-ideal');
    // Every chart downloads its picture and its data.
    for (const bar of ['#poles-export', '#control-frf-export', '#control-bump-export', '#tradeoff-export']) {
      await page.locator(bar).scrollIntoViewIfNeeded();
      const labels = await page.locator(`${bar} button`).evaluateAll((bs) => bs.map((b) => b.dataset.export));
      assert.deepEqual(labels, ['PNG', 'SVG', 'CSV', 'JSON'], bar);
    }
    // The Wk-weighted LQR's front, from the runs worker, on the chart and in its CSV.
    await page.waitForFunction(() => /designed for the Wk-weighted comfort/.test(document.querySelector('#tradeoff-wk')?.textContent ?? ''));
    const [fronts] = await Promise.all([page.waitForEvent('download'), page.locator('#tradeoff-export [data-export="CSV"]').click()]);
    const frontRows = (await (await import('node:fs/promises')).readFile(await fronts.path(), 'utf8')).trim().split('\n');
    assert.equal(frontRows.filter((r) => r.startsWith('lqr-wk,lqr-tire-weight,')).length, 15, 'the Wk-weighted front');
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#control-frf-export [data-export="JSON"]').click()]);
    const json = JSON.parse(await (await import('node:fs/promises')).readFile(await download.path(), 'utf8'));
    assert.equal(json.control.law, 'groundhook-ideal');
    assert.equal(json.closed_loop.stable, false);
    // Reset: the default page, the folds kept.
    await page.locator('#reset').click();
    await page.waitForFunction(() => document.querySelector('#control-law')?.value === 'skyhook-ideal');
    assert.equal(await page.locator('#baseline-note').count(), 0, 'the baseline dropped');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
