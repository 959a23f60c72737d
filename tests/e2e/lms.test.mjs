// An exercise in an LMS's SCORM 1.2 player, with a stand-in LMS: `qcar exercise --scorm` packs
// the built site; the package is unzipped and served, and a page that offers the SCORM 1.2 API
// (recording every call) frames the manifest's launch page as an LMS does. A right answer
// reports its score and, once every question is right, "passed"; a wrong one whose answer is
// then shown reports "failed", never "passed"; leaving the page finishes the session.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, readFile, writeFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serveDist, launch, ROOT, DIST } from './harness.mjs';

let server;
let dir;
let ex;
let launchUrl;

// The stand-in LMS: window.API records each call; the SCO is framed from the manifest.
const LMS_PAGE = (src) => `<!doctype html><html><head><meta charset="utf-8"><title>LMS</title><link rel="icon" href="data:,"><script>
window.calls = [];
const data = { 'cmi.core.lesson_status': 'not attempted' };
window.API = {
  LMSInitialize(a) { calls.push(['LMSInitialize', a]); return 'true'; },
  LMSGetValue(k) { calls.push(['LMSGetValue', k]); return data[k] ?? ''; },
  LMSSetValue(k, v) { calls.push(['LMSSetValue', k, v]); data[k] = v; return 'true'; },
  LMSCommit(a) { calls.push(['LMSCommit', a]); return 'true'; },
  LMSFinish(a) { calls.push(['LMSFinish', a]); return 'true'; },
  LMSGetLastError() { return '0'; }, LMSGetErrorString() { return ''; }, LMSGetDiagnostic() { return ''; },
};
window.data = data;
</script></head><body><iframe id="sco" src="${src}" style="width:1200px;height:900px"></iframe></body></html>`;

before(async () => {
  execFileSync('cargo', ['build', '-q', '--locked', '-p', 'qcar-cli'], { cwd: ROOT, stdio: 'inherit' });
  const qcar = (...args) => execFileSync(join(ROOT, 'target', 'debug', 'qcar'), args, { cwd: ROOT, encoding: 'utf8' });
  const asks = ['exercise', '--ask', 'body-bounce-hz,wheel-hop-hz', '--tries', '1', '--title', 'Two modes'];
  ex = JSON.parse(qcar(...asks, '--json'));
  dir = await mkdtemp(join(tmpdir(), 'qcar-scorm-'));
  const pkg = join(dir, 'exercise.zip');
  qcar(...asks, '--scorm', pkg, '--site', DIST);
  const site = join(dir, 'site');
  execFileSync('python3', ['-m', 'zipfile', '-e', pkg, site]);
  const manifest = await readFile(join(site, 'imsmanifest.xml'), 'utf8');
  const href = manifest.match(/adlcp:scormtype="sco" href="([^"]+)"/)[1];
  const params = manifest.match(/parameters="([^"]+)"/)[1].replaceAll('&amp;', '&');
  // As Moodle forges the SCO's address: the launch page, then the item's parameters.
  launchUrl = `${href}${params}`;
  assert.equal(params, ex.query, 'the exercise\'s own query');
  await writeFile(join(site, 'lms.html'), LMS_PAGE(launchUrl));
  server = await serveDist({ root: site });
});
after(async () => {
  await server?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

const calls = (page) => page.evaluate(() => window.calls);
const sets = async (page, key) => (await calls(page)).filter((c) => c[0] === 'LMSSetValue' && c[1] === key).map((c) => c[2]);

test('a right answer reports its score, both right report passed, leaving finishes', async () => {
  const { page, errors, close } = await launch({ width: 1300, height: 1000 });
  try {
    await page.goto(`${server.url}lms.html`);
    const sco = page.frameLocator('#sco');
    await sco.locator('#exercise-panel').waitFor();
    await page.waitForFunction(() => window.calls.some((c) => c[0] === 'LMSInitialize'));
    assert.deepEqual((await calls(page))[0], ['LMSInitialize', '']);
    assert.deepEqual(await sets(page, 'cmi.core.lesson_status'), ['incomplete'], 'not attempted → incomplete');
    await sco.locator('#q1-answer').fill(ex.answers['body-bounce-hz'].toFixed(4));
    await sco.locator('#q1-check').click();
    await page.waitForFunction(() => window.data['cmi.core.score.raw'] === '50');
    assert.equal((await sets(page, 'cmi.core.lesson_status')).at(-1), 'incomplete');
    assert.equal((await sets(page, 'cmi.core.score.min')).at(-1), '0');
    assert.equal((await sets(page, 'cmi.core.score.max')).at(-1), '100');
    assert.ok((await calls(page)).some((c) => c[0] === 'LMSCommit'), 'committed');
    await sco.locator('#q2-answer').fill(ex.answers['wheel-hop-hz'].toFixed(4));
    await sco.locator('#q2-check').click();
    await page.waitForFunction(() => window.data['cmi.core.lesson_status'] === 'passed');
    assert.equal(await page.evaluate(() => window.data['cmi.core.score.raw']), '100');
    assert.ok(!(await calls(page)).some((c) => c[0] === 'LMSFinish'), 'not finished while open');
    // Leaving the exercise (the LMS closes the SCO's frame) finishes the session once.
    await page.evaluate(() => { document.getElementById('sco').src = 'about:blank'; });
    await page.waitForFunction(() => window.calls.some((c) => c[0] === 'LMSFinish'));
    assert.equal((await calls(page)).filter((c) => c[0] === 'LMSFinish').length, 1);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('a wrong answer whose answer is then shown reports failed, never passed', async () => {
  const { page, errors, close } = await launch({ width: 1300, height: 1000 });
  try {
    await page.goto(`${server.url}lms.html`);
    const sco = page.frameLocator('#sco');
    await sco.locator('#exercise-panel').waitFor();
    // One try: a wrong answer shows the answer; the question is settled as not right.
    await sco.locator('#q1-answer').fill(String(ex.answers['body-bounce-hz'] * 2));
    await sco.locator('#q1-check').click();
    await sco.locator('#q1-answer-shown').waitFor();
    await page.waitForFunction(() => window.data['cmi.core.score.raw'] === '0');
    // A right answer typed after seeing it does not count.
    await sco.locator('#q1-answer').fill(ex.answers['body-bounce-hz'].toFixed(4));
    await sco.locator('#q1-check').click();
    await sco.locator('#q2-answer').fill(ex.answers['wheel-hop-hz'].toFixed(4));
    await sco.locator('#q2-check').click();
    await page.waitForFunction(() => window.data['cmi.core.lesson_status'] === 'failed');
    assert.equal(await page.evaluate(() => window.data['cmi.core.score.raw']), '50');
    assert.ok(!(await sets(page, 'cmi.core.lesson_status')).includes('passed'));
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
