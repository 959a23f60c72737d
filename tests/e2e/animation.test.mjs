// The quarter-car animation: play runs, pause stops, the scrubber and a drag on a chart move
// the time cursor of every bump chart; no console errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws, screenshot } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const cursorLeft = (page, id) =>
  page.locator(`.chart-wrap:has(#${id}) .time-cursor`).evaluate((el) => parseFloat(el.style.left));
const scrubbed = (page) => page.locator('#time-scrubber').evaluate((el) => Number(el.value));

test('play, pause, scrub and drag the time cursor', async () => {
  const { page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(server.url);
    await waitForDraws(page, '#car-chart');
    await page.locator('#play-speed').selectOption('1');
    await page.locator('#play').click();
    await page.waitForFunction(() => Number(document.querySelector('#time-scrubber').value) > 0.2);
    await page.locator('#play').click(); // pause
    const paused = await scrubbed(page);
    await page.waitForTimeout(300);
    assert.equal(await scrubbed(page), paused, 'pause stops the clock');
    assert.equal(await page.locator('#play').innerText(), 'Play');

    await page.locator('#time-scrubber').fill('0.262');
    await page.waitForFunction(() => document.querySelector('#contact-state').dataset.contact === 'airborne');
    const x1 = await cursorLeft(page, 'bump-tire-force');
    await page.locator('#time-scrubber').fill('1.5');
    await page.waitForFunction(() => document.querySelector('#contact-state').dataset.contact === 'in contact');
    const x2 = await cursorLeft(page, 'bump-tire-force');
    assert.ok(x2 > x1 + 100, `the chart cursor moved right (${x1} → ${x2})`);
    assert.equal(x2, await cursorLeft(page, 'bump-sprung-accel'), 'every chart shows the same time');

    // Press and drag on a chart: the scrubber follows.
    const chart = page.locator('#bump-travel');
    await chart.scrollIntoViewIfNeeded();
    const box = await chart.boundingBox();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.5, { steps: 5 });
    await page.mouse.up();
    const t = await scrubbed(page);
    assert.ok(t > 0.6 && t < 1.6, `dragging on the chart moved the time cursor to ${t}`);
    await page.locator('#car-animation').scrollIntoViewIfNeeded();
    await screenshot(page, 'animation');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
