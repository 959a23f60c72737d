// A student opens the page, reads the natural frequencies, drags a slider and sees them and
// the chart change; types a bad value and sees a message while the numbers stay. No console
// error allowed at any point. Runs at a phone width and a desktop width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, screenshot, waitForDraws } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const cell = (page, table, mode, q) =>
  page.locator(`#${table} tr[data-mode="${mode}"] td[data-q="${q}"]`).innerText();

for (const [width, height] of [[1440, 900], [360, 800]]) {
  test(`student flow at ${width}px`, async () => {
    const { page, errors, close } = await launch({ width, height });
    try {
      await page.goto(server.url);
      await waitForDraws(page, '#frf-chart');
      // SPEC.md: body bounce 1.37710 Hz, wheel hop 10.9925 Hz (shown to 5 significant digits).
      assert.equal(await cell(page, 'undamped-modes', 'body bounce', 'freq_hz'), '1.3771');
      assert.equal(await cell(page, 'undamped-modes', 'wheel hop', 'freq_hz'), '10.992');
      assert.equal(await cell(page, 'damped-modes', 'body bounce', 'zeta'), '0.09763');
      const before = await page.locator('#frf-chart').evaluate((c) => c.toDataURL());
      await screenshot(page, `smoke-${width}-initial`);

      await page.locator('#param-ks').fill('40000');
      await waitForDraws(page, '#frf-chart', 2);
      const body = await cell(page, 'undamped-modes', 'body bounce', 'freq_hz');
      assert.notEqual(body, '1.3771', 'a stiffer spring raises body bounce');
      assert.ok(Number(body) > 1.8 && Number(body) < 2.0, `body bounce ${body} Hz`);
      const after = await page.locator('#frf-chart').evaluate((c) => c.toDataURL());
      assert.notEqual(after, before, 'the chart redrew');

      // A bad typed value: message names the field and range; the result stays.
      await page.locator('input.param-number[data-key="ms"]').fill('-5');
      await page.locator('input.param-number[data-key="ms"]').press('Enter');
      await page.locator('#notice').waitFor();
      assert.match(await page.locator('#notice').innerText(), /Sprung mass \(ms\).*allowed 20 to 2000 kg/);
      assert.equal(await cell(page, 'undamped-modes', 'body bounce', 'freq_hz'), body);
      await screenshot(page, `smoke-${width}-after`);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}
