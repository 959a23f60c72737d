// What a student does, in a real browser, at a phone width and a desktop width: read the
// natural frequencies, drag sliders and see every panel follow, type a bad value and see a
// message while the numbers stay, switch to the report's view, try the report's asymmetric
// damper, pin a baseline and compare, hover a chart. No console error allowed at any point.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, screenshot, waitForDraws, longTasks, pageNow, current } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const cell = (page, table, mode, q) =>
  page.locator(`#${table} tr[data-mode="${mode}"] td[data-q="${q}"]`).innerText();
// The bump panel may be off screen: it takes a change once the sliders rest (slots.rs).
const metric = async (page, q) => { await current(page, "bump"); return page.locator(`#bump-metrics td[data-q="${q}"]`).innerText(); };
const draws = (page, sel) => page.locator(sel).evaluate((c) => Number(c.dataset.draws));

for (const [width, height] of [[1440, 900], [360, 800]]) {
  test(`student flow at ${width}px`, async () => {
    const { page, errors, close } = await launch({ width, height });
    try {
      await page.goto(server.url);
      await waitForDraws(page, '#frf-chart');
      await waitForDraws(page, '#bump-tire-force');
      // docs/model.md: body bounce 1.37710 Hz, wheel hop 10.9925 Hz (shown to 5 significant digits).
      assert.equal(await cell(page, 'undamped-modes', 'body bounce', 'freq_hz'), '1.3771');
      // docs/model.md: 10.9925 Hz (69.0679 rad/s / 2π = 10.99249…), shown to 5 significant digits.
      assert.equal(await cell(page, 'undamped-modes', 'wheel hop', 'freq_hz'), '10.992');
      assert.equal(await cell(page, 'damped-modes', 'body bounce', 'zeta'), '0.09763');
      assert.equal(await metric(page, 'peak_sprung_accel'), '7.456');
      assert.equal(await metric(page, 'n_liftoffs'), '1');
      await screenshot(page, `flow-${width}-initial`);
      // From here on, no task on the main thread may take 200 ms or more.
      const flowStart = await pageNow(page);
      for (const panel of ['equations-panel', 'modes-panel', 'frf-panel', 'bump-panel']) {
        await page.locator(`#${panel}`).screenshot({ path: `${process.cwd()}/target/e2e-screenshots/panel-${width}-${panel}.png` });
      }

      // Stiffer spring: body bounce rises, every chart redraws.
      const before = await page.locator('#frf-chart').evaluate((c) => c.toDataURL());
      const bumpDraws = await draws(page, '#bump-sprung-accel');
      const frfDraws = await draws(page, '#frf-chart');
      // Ks moves on a logarithmic scale: position 594 of 1000 is 1000·500^0.594 ≈ 40 100 N/m.
      await page.locator('#param-ks').fill('594');
      // Charts off screen (the FRF below the controls at 360 px) redraw once the page is idle.
      await waitForDraws(page, '#frf-chart', frfDraws + 1);
      await waitForDraws(page, '#bump-sprung-accel', bumpDraws + 1);
      const body = await cell(page, 'undamped-modes', 'body bounce', 'freq_hz');
      assert.ok(Number(body) > 1.8 && Number(body) < 2.0, `body bounce ${body} Hz`);
      assert.notEqual(await page.locator('#frf-chart').evaluate((c) => c.toDataURL()), before, 'FRF redrew');
      assert.ok((await draws(page, '#bump-sprung-accel')) > bumpDraws, 'bump charts redrew');

      // A bad typed value: message names the field and range; the result stays.
      await page.locator('input.param-number[data-key="ms"]').fill('-5');
      await page.locator('input.param-number[data-key="ms"]').press('Enter');
      await page.locator('#notice').waitFor();
      assert.match(await page.locator('#notice').innerText(), /Sprung mass \(ms\).*allowed 20 to 2000 kg/);
      assert.equal(await cell(page, 'undamped-modes', 'body bounce', 'freq_hz'), body);
      // Speed is typed in km/h and checked in km/h.
      await page.locator('input.param-number[data-key="speed"]').fill('500');
      await page.locator('input.param-number[data-key="speed"]').press('Enter');
      await page.waitForFunction(() => document.querySelector('#notice')?.innerText.includes('Speed (speed)'));
      assert.match(await page.locator('#notice').innerText(), /Speed \(speed\).*allowed 1\.8 to 252 km\/h/);

      // The report's view, one click away.
      await page.locator('#report-view').click();
      await page.waitForFunction(() => document.querySelector('#report-view').classList.contains('active'));
      assert.equal(await page.locator('#frf-unit').inputValue(), 'rad_s');

      // The report's asymmetric damper: two coefficients, no lift-off.
      await page.locator('#preset').selectOption('report-asymmetric');
      await page.locator('#param-cr').waitFor();
      assert.equal(await page.locator('input.param-number[data-key="cr"]').inputValue(), '750');
      assert.equal(await page.locator('input.param-number[data-key="cc"]').inputValue(), '250');
      assert.ok(await page.locator('#asymmetric').isChecked());
      assert.equal(await metric(page, 'n_liftoffs'), '0');
      assert.match(await page.locator('#preset-source').innerText(), /source report/);

      // Compare: pin, change, see both.
      await page.locator('#pin').click();
      await page.locator('#preset').selectOption('report-symmetric');
      await page.locator('#bump-metrics td[data-q="n_liftoffs-baseline"]').waitFor();
      assert.equal(await metric(page, 'n_liftoffs'), '1');
      assert.equal(await metric(page, 'n_liftoffs-baseline'), '0');
      assert.equal(await page.locator('#frf-chart').getAttribute('data-series'), '2');
      // Both designs named by what differs: the table heads and both curves' peaks.
      assert.deepEqual(await page.locator('#bump-metrics thead th').allInnerTexts(), ['metric', 'Cs 500', 'Cr 750 / Cc 250']);
      const peaks = await page.locator('#frf-peaks li').allInnerTexts();
      assert.ok(peaks.some((p) => p.startsWith('Cs 500: ')) && peaks.some((p) => p.startsWith('Cr 750 / Cc 250: ')), JSON.stringify(peaks));
      // ISO 8608 classes by name.
      assert.match(await page.locator('#random-class option[value="C"]').innerText(), /^C average/);

      // Hover read-out on the body-acceleration chart.
      await page.locator('#bump-sprung-accel').scrollIntoViewIfNeeded();
      const box = await page.locator('#bump-sprung-accel').boundingBox();
      await page.locator('#bump-sprung-accel').hover({ position: { x: box.width * 0.5, y: box.height * 0.5 } });
      await page.locator('.chart-wrap:has(#bump-sprung-accel) .readout').waitFor();
      // The read-out stays inside the chart, also on its right half.
      await page.locator('#bump-sprung-accel').hover({ position: { x: box.width * 0.9, y: box.height * 0.5 } });
      const tip = await page.locator('.chart-wrap:has(#bump-sprung-accel) .readout').boundingBox();
      assert.ok(tip.x >= box.x - 1 && tip.x + tip.width <= box.x + box.width + 1, `read-out inside the chart: ${JSON.stringify([tip, box])}`);
      assert.match(await page.locator('.chart-wrap:has(#bump-sprung-accel) .readout').innerText(), /Time t \(s\) = /);
      await screenshot(page, `flow-${width}-compare`);
      const long = await longTasks(page, flowStart);
      assert.ok(long.length === 0 || long[0].ms < 200, `longest task in the flow: ${JSON.stringify(long[0])}`);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}
