// The driver's seat on the page: its own bundle (model=seat), the same numbers as `qcar seat`
// (the modes, SEAT % on the random road, the bump's seat peaks and spinal dose), an occupant
// chosen (Giacomin's one-mass body: a fourth mode, the seat-to-head curve beside ISO 5982's),
// the seat's sliders moving SEAT %, the downloads carrying the CLI's keys, a bad link value
// named, an exercise on the seat; axe finds nothing at either width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';
import { serveDist, launch, waitForDraws, screenshot, axe, ROOT } from './harness.mjs';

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
const cell = async (page, table, row, col) =>
  (await page.locator(`${table} tbody tr`).nth(row).locator('td').nth(col).innerText()).trim();
const number = (s) => Number(s.replace(/[^0-9.eE+-].*$/, ''));

test('the seat: the CLI\'s numbers, an occupant model, sliders, downloads, a bad link value', async () => {
  const random = qcar('seat', 'random', '--json');
  const modal = qcar('seat', 'modal', '--json', '--occupant', 'giacomin');
  const bump = qcar('seat', 'bump', '--json', '--shape', 'pothole', '--occupant', 'giacomin');
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=seat`);
    await waitForDraws(page, '#seat-frf-chart');
    assert.equal(await page.locator('#model-switch a[aria-current]').innerText(), 'Seat');
    assert.deepEqual(await page.locator('#panel-index a').evaluateAll((as) => as.map((a) => a.dataset.panel)),
      ['modes', 'frf', 'bump', 'random', 'design']);
    // A rigid occupant: three modes; SEAT % as the CLI prints it, to the shown digit.
    assert.equal(await page.locator('#seat-modal-table tbody tr').count(), 3);
    await page.locator('#seat-card').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => /SEAT [0-9.]+ %/.test(document.getElementById('seat-card')?.innerText ?? ''));
    const shown = Number((await page.locator('#seat-card').innerText()).match(/SEAT ([0-9.]+) %/)[1]);
    assert.equal(shown, Number(random.rms.seat.seat_value_percent.toFixed(1)));

    // Giacomin's body on a pothole: four modes (the CLI's frequencies), the head's curve beside ISO 5982's.
    await page.locator('#occupant').selectOption('giacomin');
    await page.waitForFunction(() => document.querySelectorAll('#seat-modal-table tbody tr').length === 4);
    for (const [i, m] of modal.damped.entries()) {
      const row = page.locator('#seat-modal-table tbody tr').nth(i);
      assert.equal((await row.locator('th').innerText()).trim(), m.label);
      // fd, the damped frequency: the table's second number, to its four digits.
      assert.equal(number(await cell(page, '#seat-modal-table', i, 1)), Number(m.freq_hz.toPrecision(4)), m.label);
    }
    assert.match(await page.locator('#seat-isolation').innerText(), /ISO 5982/);
    const bumpBefore = await page.locator('#seat-bump-table').innerText();
    await page.locator('#shape').selectOption('pothole');
    await page.locator('#seat-bump-table').scrollIntoViewIfNeeded();
    // The pothole's run in place of the bump's (the panel follows the input once it runs).
    const seatPeak = String(Number(bump.metrics.seat.peak_accel_m_s2.toPrecision(3)));
    await page.waitForFunction(([b, want]) => {
      const t = document.getElementById('seat-bump-table')?.innerText ?? '';
      return t !== b && t.includes(want);
    }, [bumpBefore, seatPeak]);
    const rows = Object.fromEntries((await page.locator('#seat-bump-table tr').evaluateAll((trs) =>
      trs.map((tr) => [...tr.querySelectorAll('th, td')].map((c) => c.innerText.trim())))).map(([k, v]) => [k, v]));
    assert.equal(number(rows['Peak seat acceleration |z̈t| (m/s²)']), Number(bump.metrics.seat.peak_accel_m_s2.toPrecision(3)));
    assert.equal(number(rows['ISO 2631-5 spinal dose D_z (m/s²)']), Number(bump.metrics.seat.spine_dose_m_s2.toPrecision(3)));

    // A softer seat damper moves SEAT %, and the link carries it under the CLI's flag.
    const before = await page.locator('#seat-card').innerText();
    await page.locator('.param-number[data-key="seat-cs"]').fill('300');
    await page.locator('.param-number[data-key="seat-cs"]').press('Enter');
    await page.waitForFunction((b) => document.getElementById('seat-card').innerText !== b, before);
    await page.waitForFunction(() => new URLSearchParams(location.search).get('seat-cs') === '300');
    assert.equal(new URLSearchParams(new URL(page.url()).search).get('occupant'), 'giacomin');

    // The downloads: the CLI's keys, made by the worker.
    const rj = await grab(page, '#random-panel .export button[data-export="JSON"]');
    assert.match(rj.name, /\.json$/);
    const r = JSON.parse(rj.text);
    assert.equal(r.parameters['seat-cs'], 300);
    assert.ok(r.rms.seat.seat_value_percent > 0 && r.occupant.model === 'giacomin', rj.text.slice(0, 300));
    const bj = JSON.parse((await grab(page, '#bump-panel .export button[data-export="JSON"]')).text);
    assert.ok('seat' in bj.metrics && 'spine_dose_m_s2' in bj.metrics.seat, Object.keys(bj.metrics).join());
    assert.ok('other_damping_j' in bj.energy, 'the seat\'s dampers in the energy budget');
    const csv = (await grab(page, '#frf-panel .export button[data-export="CSV"]')).text;
    assert.match(csv.split('\n')[0], /seat_transmissibility/);
    await screenshot(page, 'seat-1440');
    assert.deepEqual(await axe(page), [], 'axe at 1440 px');

    // A bad link value is named with its range; the rest of the link still applies.
    await page.goto(`${server.url}?model=seat&seat-ks=-5&occupant=boileau&seat-mass=20`);
    await page.locator('#notice').waitFor();
    const notice = await page.locator('#notice').innerText();
    assert.match(notice, /seat-ks=-5: out of range/);
    assert.match(notice, /occupant=boileau: allowed rigid, giacomin/);
    assert.equal(await page.locator('.param-number[data-key="seat-mass"]').inputValue(), '20');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('an exercise on the seat, and the page at a phone\'s width', async () => {
  const ex = qcar('exercise', '--model', 'seat', '--ask', 'seat-hz,seat-value', '--tolerance', '2%', '--json');
  const { page, errors, close } = await launch({ width: 360, height: 800 });
  try {
    await page.goto(`${server.url}${ex.query}`);
    await page.locator('#exercise-panel').waitFor();
    assert.equal(await page.locator('.export button').count(), 0);
    await page.locator('#q1-answer').fill(String(ex.answers['seat-hz'].toFixed(3)));
    await page.locator('#q1-check').click();
    await page.waitForFunction(() => document.getElementById('q1-verdict').innerText.startsWith('✔'));
    await page.locator('#q2-answer').fill(String((ex.answers['seat-value'] * 1.2).toFixed(2)));
    await page.locator('#q2-check').click();
    await page.waitForFunction(() => /too high/i.test(document.getElementById('q2-verdict').innerText));
    await page.goto(`${server.url}?model=seat`);
    await waitForDraws(page, '#seat-frf-chart');
    await screenshot(page, 'seat-360');
    assert.deepEqual(await axe(page), [], 'axe at 360 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
