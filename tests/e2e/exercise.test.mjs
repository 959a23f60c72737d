// The exercise page (model=exercise, its own bundle): links made by `qcar exercise`; a hidden
// value is never in the page's text, the URL bar after an edit, or a download (none is
// offered); a wrong answer says which way (not the answer), a right one ✔, "Reveal" shows the
// answer and its working; each variant's answers on the page are the CLI's; a tampered link
// gets a notice and the ordinary page; axe finds nothing at a phone's and a desktop's width.
// Screenshots: target/e2e-screenshots/exercise-*.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { serveDist, launch, waitForDraws, screenshot, axe, ROOT } from './harness.mjs';

let server;
let qcar;
before(async () => {
  server = await serveDist();
  execFileSync('cargo', ['build', '-q', '--locked', '-p', 'qcar-cli'], { cwd: ROOT, stdio: 'inherit' });
  qcar = (...args) => execFileSync(join(ROOT, 'target', 'debug', 'qcar'), args, { cwd: ROOT, encoding: 'utf8' });
});
after(async () => { await server?.close(); });

const sig4 = (v) => Number(Number(v).toPrecision(4));
const MYSTERY = ['--ask', 'ms,body-bounce-hz,peak-body-accel', '--tolerance', '5%', '--hide', 'ms,ks', '--show', 'bump',
  '--title', 'The mystery car'];

/** Whether `text` shows the number `t` on its own (not as digits of another number). */
const shows = (text, t) => new RegExp(`(^|[^0-9.,])${t.replace(/[.,]/g, (c) => `\\${c}`)}(?![0-9]|[.,][0-9])`).test(text);

/** Every text the student can see or copy: the page's text, the inputs' values, the URL. */
const everything = (page) => page.evaluate(() => [
  document.body.innerText,
  ...[...document.querySelectorAll('input, textarea')].map((i) => i.value),
  location.href,
].join('\n'));

test('an exercise: nothing hidden shows, wrong then right, reveal, the variants are the CLI\'s', async () => {
  const variants = JSON.parse(qcar('exercise', ...MYSTERY, '--variants', '3', '--seed', '4', '--vary', 'ms=200..320,ks=15000..25000', '--json'));
  assert.equal(variants.length, 3);
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    for (const [n, v] of variants.entries()) {
      await page.goto(`${server.url}${v.query}`);
      await waitForDraws(page, '#bump-sprung-accel');
      assert.equal(await page.locator('#exercise-panel h2').innerText(), 'The mystery car');
      // Only the bump panel, no slider of Ms or Ks, no download, and the values nowhere.
      assert.deepEqual(await page.locator('.panel-slot').evaluateAll((s) => s.map((e) => e.dataset.panel)), ['bump']);
      assert.equal(await page.locator('.param-number[data-key="ms"], .param-number[data-key="ks"]').count(), 0);
      assert.equal(await page.locator('.export button:visible').count(), 0);
      const ms = v.answers.ms;
      const ks = Number(new URLSearchParams(Buffer.from(new URLSearchParams(v.query).get('hidden'), 'base64url').toString()).get('ks'));
      const hiddenTexts = [String(ms), String(ks), ks.toLocaleString('en-US'), (ks / 1000).toString()];
      const seen = () => everything(page);
      for (const t of hiddenTexts) assert.ok(!shows(await seen(), t), `variant ${n + 1}: ${t} is on the page`);
      if (n === 0) {
        // An edit of a slider the student has: the URL bar is not rewritten, the values stay out.
        const mu = page.locator('.param-number[data-key="mu"]');
        await mu.fill('45');
        await mu.press('Enter');
        await page.waitForFunction(() => document.querySelector('.param-number[data-key="mu"]').value === '45');
        for (const t of hiddenTexts) assert.ok(!shows(await seen(), t), `after an edit: ${t} is on the page`);
        // Wrong (too high): which way, never the answer.
        await page.locator('#q1-answer').fill(String(Math.round(ms * 1.6)));
        await page.locator('#q1-answer').press('Enter');
        await page.waitForFunction(() => /Too high|too high/.test(document.getElementById('q1-verdict').innerText));
        assert.ok(!(await page.locator('#q1-verdict').innerText()).includes(String(ms)));
        assert.equal(await page.locator('#q1-value').count(), 0, 'not revealed after one wrong try');
        // Not a number: the message says what is expected.
        await page.locator('#q1-answer').fill('heavy');
        await page.locator('#q1-check').click();
        await page.waitForFunction(() => document.getElementById('q1-verdict').innerText.includes('type a number in kg'));
        // Right at the tolerance's edge (5 % under), with the unit typed.
        await page.locator('#q1-answer').fill(`${(ms * 0.951).toFixed(2)} kg`);
        await page.locator('#q1-check').click();
        await page.waitForFunction(() => document.getElementById('q1-verdict').innerText.startsWith('✔'));
        // Back to the exercise's car: the slider as handed out.
        await page.locator('#back-to-exercise').click();
        await page.waitForFunction(() => document.querySelector('.param-number[data-key="mu"]').value !== '45');
        // Three wrong tries show the answer with its working.
        for (let i = 0; i < 3; i++) {
          await page.locator('#q2-answer').fill('0.2');
          await page.locator('#q2-check').click();
          await page.waitForFunction((k) => document.getElementById('q2-card').innerText.includes(`Wrong so far: ${k}.`), i + 1);
        }
        await page.locator('#q2-value').waitFor();
        assert.match(await page.locator('#q2-answer-shown').innerText(), /det\(K − ω²M\) = 0/);
        await screenshot(page, 'exercise-1440');
        assert.deepEqual(await axe(page), [], 'axe at 1440 px');
      }
      // Every answer on the page, revealed, is the CLI's (to the four digits shown).
      for (const [i, key] of ['ms', 'body-bounce-hz', 'peak-body-accel'].entries()) {
        const q = i + 1;
        if (await page.locator(`#q${q}-reveal`).count()) await page.locator(`#q${q}-reveal`).click();
        const shown = Number((await page.locator(`#q${q}-value`).innerText()).split(' ')[0]);
        assert.equal(shown, sig4(v.answers[key]), `variant ${n + 1}, ${key}`);
      }
    }
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('every car parameter hidden: none of them anywhere on the page, the damper\'s charts left out', async () => {
  const values = { ms: 293.7, mu: 43.9, ks: 23170, kt: 191300, ct: 213.7, cs: 777.7 };
  const car = Object.entries(values).flatMap(([k, v]) => [`--${k === 'cs' ? 'cc' : k}`, String(v)].concat(k === 'cs' ? ['--cr', String(v)] : []));
  const { query } = JSON.parse(qcar('exercise', '--ask', 'cs', '--hide', 'ms,mu,ks,kt,ct,cs', ...car, '--json'));
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}${query}`);
    await waitForDraws(page, '#bump-sprung-accel');
    await waitForDraws(page, '#frf-chart');
    // The default panels: those that print no hidden value (no equations, modes or random road).
    assert.deepEqual(await page.locator('.panel-slot').evaluateAll((s) => s.map((e) => e.dataset.panel)), ['frf', 'bump']);
    const keys = await page.locator('.param-number').evaluateAll((els) => els.map((e) => e.dataset.key).sort());
    assert.deepEqual(keys, ['duration', 'height', 'length', 'speed'], 'only the road\'s sliders');
    assert.equal(await page.locator('#bump-damper-coeff:visible, #damper-fv-chart:visible').count(), 0);
    const text = await everything(page);
    for (const v of Object.values(values)) {
      for (const t of [String(v), v.toLocaleString('en-US')]) assert.ok(!shows(text, t), `${t} is on the page`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('make an exercise on the page: from the quarter car\'s sliders to a student\'s link', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?ms=317&cc=640&cr=640`);
    await page.locator('.param-number[data-key="ms"]').waitFor();
    await page.locator('#model-switch a[data-model="exercise"]').click();
    await page.locator('#author-panel').waitFor();
    assert.equal(await page.locator('#model-switch a[aria-current]').innerText(), 'Exercise');
    // The car came along.
    assert.equal(await page.locator('.param-number[data-key="ms"]').inputValue(), '317');
    // Ask Ms within 5 % with a hint, hide it: the equations cannot be shown any more.
    await page.locator('#author-q1').selectOption('ms');
    await page.locator('#author-tol1').fill('5%');
    await page.locator('#author-hint1').fill('the static tire load');
    await page.locator('#author-title').fill('Weigh the car');
    assert.equal(await page.locator('#author-show-equations').isDisabled(), false);
    await page.locator('#author-hide-ms').check();
    assert.equal(await page.locator('#author-show-equations').isDisabled(), true);
    assert.equal(await page.locator('#author-show-equations').isChecked(), false);
    await page.locator('#author-show-modes').uncheck();
    await page.waitForFunction(() => document.getElementById('author-answer1').innerText.includes('317.0 kg'));
    // A bad tolerance: the reader's own message, and no link to copy.
    await page.locator('#author-tol1').fill('lots');
    await page.locator('#author-error').waitFor();
    assert.match(await page.locator('#author-error').innerText(), /tol1: tolerance "lots": a percentage/);
    assert.equal(await page.locator('#author-copy').isDisabled(), true);
    await page.locator('#author-tol1').fill('5%');
    const link = await page.locator('#author-link').inputValue();
    assert.ok(link.includes('model=exercise') && link.includes('q1=ms') && link.includes('hide=ms') && !link.includes('317'), link);
    await page.locator('#author-copy-embed').click();
    assert.match(await page.locator('#author-embed').inputValue(), /^<iframe src="[^"]*model=exercise&amp;/);
    // As a student: the question, no Ms anywhere, the answer on Reveal.
    await page.goto(link);
    await page.locator('#q1-text').waitFor();
    assert.equal(await page.locator('#exercise-panel h2').innerText(), 'Weigh the car');
    assert.match(await page.locator('#q1-text').innerText(), /What is the sprung mass Ms \(kg\)\? Answer within 5%/);
    assert.deepEqual(await page.locator('.panel-slot').evaluateAll((s) => s.map((e) => e.dataset.panel)), ['frf', 'bump', 'random']);
    assert.ok(!shows(await everything(page), '317'));
    await page.locator('#q1-reveal').click();
    assert.equal(await page.locator('#q1-value').innerText(), '317.0 kg');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the author is told which shown panel prints an asked answer, or a figure within its tolerance', async () => {
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}?model=exercise`);
    await page.locator('#author-panel').waitFor();
    await page.locator('#author-q1').selectOption('body-bounce-hz');
    await page.locator('#author-tol1').fill('2%');
    const notes = () => page.locator('#author-panel .note.warn').allInnerTexts();
    // The modes panel shows f1; the equations print ω1; the frequency response's resonance is
    // within 2 % of it (the lecturer's read of exercise 1).
    for (const [panel, on] of [['modes', false], ['equations', true], ['frf', false], ['bump', true]]) {
      const box = page.locator(`#author-show-${panel}`);
      if (on) await box.check();
      else await box.uncheck();
    }
    await page.waitForFunction(() => [...document.querySelectorAll('#author-panel .note.warn')].some((n) => n.innerText.includes('equations')));
    assert.match((await notes()).join('\n'), /body-bounce-hz: the equations panel prints ω1 = 8\.65257 rad\/s, the answer within its tolerance/);
    await page.locator('#author-show-equations').uncheck();
    await page.locator('#author-show-frf').check();
    await page.waitForFunction(() => [...document.querySelectorAll('#author-panel .note.warn')].some((n) => n.innerText.includes('frf')));
    assert.match((await notes()).join('\n'), /body-bounce-hz: the frf panel prints a resonance at 1\.36\d\d Hz/);
    await page.locator('#author-show-frf').uncheck();
    await page.waitForFunction(() => document.querySelectorAll('#author-panel .note.warn').length === 0);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('predict, then see: doubling Cr, the prediction committed before both results are shown', async () => {
  const v = JSON.parse(qcar('exercise', '--cc', '250', '--cr', '750', '--predict', 'peak-body-accel', '--change', 'cr*2', '--show', 'bump', '--json'));
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}${v.query}`);
    await waitForDraws(page, '#bump-sprung-accel');
    assert.match(await page.locator('#predict-text').innerText(),
      /Doubling Cr: will the peak body acceleration over the bump go up or down, and by about how much\?/);
    // Nothing shown before the commit; the commit needs a direction.
    assert.equal(await page.locator('#predict-table').count(), 0);
    assert.equal(await page.locator('#predict-commit').isDisabled(), true);
    const series = await page.locator('#bump-sprung-accel').evaluate((c) => Number(c.dataset.series));
    // What the prediction is about is locked until it is committed (the lecturer's read: moving
    // Cr showed the result first); the other sliders move.
    assert.equal(await page.locator('#param-cr').isDisabled(), true);
    assert.equal(await page.locator('.param-number[data-key="cr"]').isDisabled(), true);
    assert.match(await page.locator('.param.locked').getAttribute('title'), /Locked until you commit your prediction/);
    assert.equal(await page.locator('#param-cc').isDisabled(), false);
    await page.locator('#predict-way').selectOption('down');
    await page.locator('#predict-by').fill('10');
    await page.locator('#predict-commit').click();
    await page.locator('#predict-table').waitFor();
    // Both values are the CLI's; the verdict names both directions; the sliders show the change.
    const sig4 = (x) => Number(x.toPrecision(4));
    assert.equal(Number((await page.locator('#predict-before').innerText()).split(' ')[0]), sig4(v.prediction.before));
    assert.equal(Number((await page.locator('#predict-after').innerText()).split(' ')[0]), sig4(v.prediction.after));
    assert.ok(v.prediction.relative_change > 0.02);
    assert.match(await page.locator('#predict-verdict').innerText(), /✘ You said down; it went up\. You said by about 10\.0 %; it changed by 22\.7 %\./);
    assert.equal(await page.locator('#predict-commit').isDisabled(), true);
    assert.equal(await page.locator('#predict-way').inputValue(), 'down', 'the prediction stays as committed');
    assert.equal(await page.locator('#predict-change').innerText(), '+22.7 %');
    // The row names the quantity, not its key.
    assert.equal(await page.locator('#predict-table tbody th').innerText(), 'Peak body acceleration over the bump');
    assert.equal(await page.locator('#param-cr').isDisabled(), false, 'committed: Cr moves again');
    await page.waitForFunction(() => document.querySelector('.param-number[data-key="cr"]')?.value === '1500');
    // The car as handed out is the pinned baseline: dashed on the charts (more series).
    await page.waitForFunction((n) => Number(document.getElementById('bump-sprung-accel')?.dataset.series) > n, series);
    await screenshot(page, 'exercise-predict-1440');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('a tampered exercise link: a notice naming what is wrong, and the ordinary page', async () => {
  const { query } = JSON.parse(qcar('exercise', ...MYSTERY, '--json'));
  const { page, errors, close } = await launch({ width: 390, height: 844 });
  try {
    await page.goto(`${server.url}${query.replace('hidden=', 'hidden=%21')}`);
    await page.locator('#notice').waitFor();
    assert.match(await page.locator('#notice').innerText(), /This exercise link is damaged \(hidden: the link's hidden values are damaged/);
    assert.equal(await page.locator('#exercise-panel').count(), 0);
    assert.equal(await page.locator('.panel-slot').count(), 5);
    // A good link at a phone's width: the questions first, the index lists the panels shown.
    await page.goto(`${server.url}${query}`);
    await waitForDraws(page, '#bump-sprung-accel');
    await page.waitForFunction(() => [...document.querySelectorAll('#panel-index a')].map((a) => a.dataset.panel).join() === 'bump');
    await screenshot(page, 'exercise-390');
    assert.deepEqual(await axe(page), [], 'axe at 390 px');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('an exercise on the half car and on the control page: each model\'s own quantities, hidden values out of sight', async () => {
  const hc = JSON.parse(qcar('exercise', '--model', 'half-car', '--ask', 'pitch-hz,bounce-centre', '--tolerance', '2%', '--hide', 'iy', '--title', 'Pitch', '--json'));
  const ct = JSON.parse(qcar('exercise', '--model', 'control', '--control', 'groundhook-ideal', '--ask', 'invariant-accel-hz,law-road-holding', '--hide', 'ms', '--json'));
  const { page, errors, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(`${server.url}${hc.query}`);
    await waitForDraws(page, '#hc-frf-chart');
    assert.equal(await page.locator('#exercise-panel h2').innerText(), 'Pitch');
    // The equations print Iy: left out; its slider too; nothing to download.
    assert.deepEqual(await page.locator('.panel-slot').evaluateAll((s) => s.map((e) => e.dataset.panel)), ['modes', 'frf', 'bump', 'random']);
    assert.equal(await page.locator('.param-number[data-key="iy"]').count(), 0);
    assert.equal(await page.locator('.export button').count(), 0);
    const iy = new URLSearchParams(Buffer.from(new URLSearchParams(hc.query).get('hidden'), 'base64url').toString()).get('iy');
    assert.ok(!shows(await everything(page), iy), `Iy ${iy} is on the page`);
    // Right to the digits the CLI gives.
    await page.locator('#q1-answer').fill(String(hc.answers['pitch-hz'].toFixed(3)));
    await page.locator('#q1-check').click();
    await page.waitForFunction(() => document.getElementById('q1-verdict').innerText.startsWith('✔'));
    await page.locator('#q2-reveal').click();
    assert.equal(Number((await page.locator('#q2-value').innerText()).split(' ')[0]), sig4(hc.answers['bounce-centre']));
    // The control page's: the law panel names the invariant point, so the CLI warned; its answer here too.
    assert.ok(ct.warnings.some((w) => w.startsWith('invariant-accel-hz: the law panel')), ct.warnings.join(' | '));
    await page.goto(`${server.url}${ct.query}`);
    await waitForDraws(page, '#control-frf-chart');
    await page.locator('#q2-reveal').click();
    assert.equal(Number((await page.locator('#q2-value').innerText()).split(' ')[0]), sig4(ct.answers['law-road-holding']));
    assert.equal(await page.locator('.param-number[data-key="ms"]').count(), 0);
    // Make an exercise from the half car's own page: its author's form, its quantities.
    await page.goto(`${server.url}?model=half-car`);
    const href = await page.locator('#make-exercise').getAttribute('href');
    assert.match(href, /model=half-car&exercise=1&/);
    await page.goto(href);
    await page.locator('#author-panel').waitFor();
    const asks = await page.locator('#author-q1 option').evaluateAll((os) => os.map((o) => o.value));
    assert.ok(asks.includes('pitch-hz') && asks.includes('bounce-null-speed') && !asks.includes('body-bounce-hz'), asks.join());
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
