// Publishing anywhere: the built site served under a sub-folder (/qcar/, as a GitHub Pages
// project site or an LMS folder would), the embed example's iframes fitting their panels, the
// "Copy embed code" snippet, a printed handout, and the page offline after one visit. Fails
// on any 404 and any console error.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws, screenshot } from './harness.mjs';

let server;
before(async () => { server = await serveDist({ prefix: '/qcar/' }); });
after(async () => { await server?.close(); });

test('the site works from a sub-folder: the page, a slider, the embed example', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(server.url);
    await waitForDraws(page, '#frf-chart');
    await waitForDraws(page, '#bump-sprung-accel');
    const before = Number(await page.locator('#frf-chart').evaluate((c) => c.dataset.draws));
    await page.locator('input.param-number[data-key="ms"]').fill('400');
    await page.locator('input.param-number[data-key="ms"]').press('Enter');
    await waitForDraws(page, '#frf-chart', before + 1);
    await page.locator('#copy-link').click();
    assert.match(await page.locator('#permalink').inputValue(), /\/qcar\/\?ms=400/);

    await page.goto(`${server.url}embed-example.html`);
    const frames = page.locator('iframe');
    assert.equal(await frames.count(), 2);
    for (const id of ['#embed-frf', '#embed-bump']) {
      await page.locator(id).scrollIntoViewIfNeeded();
      const frame = page.frameLocator(id);
      await frame.locator('canvas.chart').first().waitFor();
      // The resize script fitted the iframe to the panel's own height (within a few px).
      await page.waitForFunction((sel) => document.querySelector(sel).style.height !== '', id);
      const shown = await page.locator(id).evaluate((f) => f.getBoundingClientRect().height);
      const content = await frame.locator('html').evaluate((h) => h.scrollHeight);
      assert.ok(Math.abs(shown - content) <= 4, `${id}: iframe ${shown}px, content ${content}px`);
    }
    assert.deepEqual(server.missing, []);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('"Copy embed code" gives an iframe that loads, sizes itself and shows the chosen controls', async () => {
  const { page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(`${server.url}?cr=900`);
    await waitForDraws(page, '#frf-chart');
    await page.locator('#embed-code summary').click();
    await page.locator('#embed-panel').selectOption('bump');
    await page.locator('#embed-controls').fill('speed, height');
    await page.locator('#embed-controls').press('Enter');
    await page.locator('#copy-embed').click();
    assert.equal(await page.locator('#embed-copied').innerText(), 'Embed code copied');
    const code = await page.locator('#embed-snippet').inputValue();
    assert.match(code, /^<iframe src="http:\/\/127\.0\.0\.1:\d+\/qcar\/\?ms=240&amp;/);
    assert.match(code, /cr=900/);
    assert.match(code, /embed=bump&amp;controls=speed%2Cheight/);
    assert.match(code, /qcar-lab:height/);
    // Pasted into a page of notes (another origin here: the message works across origins).
    // (Its own icon, as www/embed-example.html has: without one the browser asks this server
    // for /favicon.ico whenever it gets round to it, which the missing-files checks would see.)
    await page.setContent(`<!DOCTYPE html><html><head><link rel="icon" href="data:,"></head><body><h1>Notes</h1>${code}</body></html>`);
    const frame = page.frameLocator('iframe');
    await frame.locator('#param-speed').waitFor();
    assert.equal(await frame.locator('#param-ms').count(), 0, 'only the chosen controls');
    await page.waitForFunction(() => document.querySelector('iframe').style.height !== '');
    const h = await page.locator('iframe').evaluate((f) => f.getBoundingClientRect().height);
    assert.ok(h > 400, `the iframe fitted its panel: ${h}px`);
    assert.deepEqual(server.missing, []);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('printing gives a handout: parameters at the top, charts, no controls', async () => {
  const { page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(`${server.url}?crh=300&cr=750&cc=250&asym=1`);
    await waitForDraws(page, '#bump-sprung-accel');
    await page.emulateMedia({ media: 'print' });
    assert.equal(await page.locator('.params').isVisible(), false, 'no controls');
    assert.equal(await page.locator('#print-summary').isVisible(), true);
    assert.match(await page.locator('#print-summary').innerText(), /Sprung mass Ms = 240 kg.*Rebound damping Cr = 750/s);
    const charts = await page.locator('canvas.chart').evaluateAll((cs) => cs.filter((c) => c.getBoundingClientRect().height > 50).length);
    assert.ok(charts >= 10, `${charts} charts laid out for print`);
    const pdf = await page.pdf({ format: 'A4', printBackground: true });
    const text = pdf.toString('latin1');
    const pages = (text.match(/\/Type\s*\/Page(?!s)/g) ?? []).length;
    assert.ok(pages >= 2 && pages <= 16, `${pages} pages`);
    const images = (text.match(/\/Subtype\s*\/Image/g) ?? []).length;
    assert.ok(images >= 8, `${images} chart images in the PDF`);
    await page.emulateMedia({ media: 'screen' });
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the half car prints a handout too: its values at the top, every panel charted, no controls', async () => {
  const { page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(`${server.url}?model=half-car&ks-rear=26000&speed=15`);
    await waitForDraws(page, '#hc-frf-chart');
    await page.emulateMedia({ media: 'print' });
    assert.equal(await page.locator('.params').isVisible(), false, 'no controls');
    const summary = await page.locator('#print-summary').innerText();
    assert.match(summary, /Body mass \(one side\) M = 420 kg/);
    assert.doesNotMatch(summary, /Knee velocity/, 'no two-stage damper, no knee');
    assert.match(summary, /Spring rate, rear Ksr = 26000 N\/m/);
    assert.match(summary, /Speed V = 15 m\/s/);
    assert.match(summary, /model=half-car/);
    // Before printing every panel counts as seen: the bump below the fold is drawn too.
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    await waitForDraws(page, '#hc-bump-chart-canvas');
    const pdf = await page.pdf({ format: 'A4', printBackground: true });
    const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page(?!s)/g) ?? []).length;
    assert.ok(pages >= 2 && pages <= 14, `${pages} pages`);
    await page.emulateMedia({ media: 'screen' });
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('offline after the first visit, and a new page is fetched when online', async () => {
  const { context, page, errors, close } = await launch({ width: 1280, height: 900 });
  try {
    await page.goto(server.url);
    await waitForDraws(page, '#frf-chart');
    await page.evaluate(async () => { await navigator.serviceWorker.ready; });
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
    await context.setOffline(true);
    await page.reload();
    await waitForDraws(page, '#frf-chart');
    await waitForDraws(page, '#bump-sprung-accel');
    assert.match(await page.locator('h1').innerText(), /Quarter-Car Lab/);
    await context.setOffline(false);
    // Online again, the page comes from the network (network first): a query the cache never
    // saw is served and applied.
    await page.goto(`${server.url}?ms=333`);
    await page.waitForFunction(() => document.querySelector('.param-number[data-key="ms"]')?.value === '333');
    await screenshot(page, 'publish-offline');
    assert.deepEqual(server.missing, []);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
