// The random-road panel: a rougher class doubles every RMS, the nonlinear run shows its table,
// the class and seed go into the link; no console errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws, screenshot } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const rms = async (page) => Number((await page.locator('#random-rms td[data-q="accel"]').innerText()).trim());

test('random road: classes, the nonlinear run and the link', async () => {
  const { page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(server.url);
    await waitForDraws(page, '#design-map');
    const c = await rms(page);
    await page.locator('#random-class').selectOption('D');
    await page.waitForFunction((c) => Number(document.querySelector('#random-rms td[data-q="accel"]').innerText) > 1.5 * c, c);
    const d = await rms(page);
    assert.ok(Math.abs(d / c - 2) < 0.01, `one class up doubles the RMS: ${c} → ${d}`);
    await page.locator('#random-seed').fill('42');
    await page.locator('#random-seed').press('Enter');
    await page.locator('#run-random').click();
    await page.locator('#random-time-domain').waitFor();
    assert.match(await page.locator('#random-time-domain caption').innerText(), /class D road, seed 42/);
    assert.match(await page.locator('#random-time-domain td[data-q="td-airborne"]').innerText(), /%$/);
    await page.waitForFunction(() => location.search.includes('class=D') && location.search.includes('seed=42'));
    await page.locator('#random-panel').scrollIntoViewIfNeeded();
    await screenshot(page, 'random');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
