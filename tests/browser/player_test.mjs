// Loads player pages written by `multibody-sim run --html` in headless
// Chromium (Debian's, through playwright-core) and checks what a user would
// see: the page gets ready with WebGL and more than 10 frames, logs no
// error, asks the network for nothing (it runs offline), shows names as
// text and runs none, and draws the bodies where the trajectory CSV of the
// same run (`--out`, the solver's coordinates) puts them.
//
//   node player_test.mjs NODE_MODULES_DIR SCREENSHOT_DIR NAME:PAGE.html:TRAJECTORY.csv ...
//
// Exit 0: all passed; 1: a check failed; 77: no Chromium (ctest: skipped).
import { createRequire } from 'node:module';
import { existsSync, readFileSync, mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, shots, ...cases] = process.argv.slice(2);
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromium)) {
  console.log(`SKIPPED: no Chromium at ${chromium} (scripts/setup.sh installs Debian's chromium)`);
  process.exit(77);
}
const require = createRequire(join(modules, 'noop.js'));
const { chromium: launcher } = require('playwright-core');

let failures = 0, passed = 0;
function check(ok, what) {
  if (ok) ++passed;
  else ++failures;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

// The last row of a CSV as {column: number}.
function lastRow(path) {
  const lines = readFileSync(path, 'utf8').trim().split('\n');
  const header = lines[0].split(','), row = lines[lines.length - 1].split(',').map(Number);
  return Object.fromEntries(header.map((h, i) => [h, row[i]]));
}

const browser = await launcher.launch({
  executablePath: chromium,
  args: ['--no-sandbox', '--disable-gpu', '--use-gl=angle', '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
mkdirSync(shots, { recursive: true });
for (const spec of cases) {
  const [name, html, csv] = spec.split(':');
  const url = pathToFileURL(resolve(html)).href;
  const context = await browser.newContext({ viewport: { width: 1100, height: 760 }, offline: true });
  const page = await context.newPage();
  const consoleErrors = [], requests = [], dialogs = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });
  await context.route('**/*', (route) => {
    if (route.request().url() === url) return route.continue();
    requests.push(route.request().url());
    return route.abort();
  });
  await page.goto(url);
  await page.waitForFunction(
    () => document.body.dataset.ready === 'true' || document.getElementById('errors').textContent !== '',
    null, { timeout: 60000 });
  const state = await page.evaluate(() => ({
    ready: document.body.dataset.ready,
    frames: Number(document.body.dataset.frames),
    errors: document.getElementById('errors').textContent,
    title: document.getElementById('title').textContent,
    images: document.querySelectorAll('img').length,
  }));
  check(state.ready === 'true', `${name}: data-ready="true"`);
  check(state.frames > 10, `${name}: data-frames = ${state.frames} > 10`);
  check(state.errors === '', `${name}: no error written to the page ${JSON.stringify(state.errors)}`);

  // The last frame against the trajectory CSV: every body's centre of mass
  // (the CSV's BODY.x, .y, .z) and, for a rigid body, its axes (BODY.d1_x ...).
  await page.evaluate(() => { window.hamiltonPlayer.pause(); window.hamiltonPlayer.seek(window.hamiltonPlayer.frames - 1); });
  const row = lastRow(csv);
  const bodies = await page.evaluate(() => window.hamiltonPlayer.bodyNames);
  let worst = 0;
  for (let i = 0; i < bodies.length; ++i) {
    const b = bodies[i];
    const com = await page.evaluate(([k]) => {
      const d = JSON.parse(document.getElementById('hamilton-data').textContent);
      return window.hamiltonPlayer.bodyPoint(k, d.bodies[k].com);
    }, [i]);
    ['x', 'y', 'z'].forEach((c, k) => { worst = Math.max(worst, Math.abs(com[k] - row[`${b}.${c}`])); });
    if (`${b}.d1_x` in row) {
      const axes = await page.evaluate(([k]) => window.hamiltonPlayer.bodyAxes(k), [i]);
      for (let a = 0; a < 3; ++a)
        ['x', 'y', 'z'].forEach((c, k) => { worst = Math.max(worst, Math.abs(axes[3 * a + k] - row[`${b}.d${a + 1}_${c}`])); });
    }
  }
  check(bodies.length > 0 && worst < 1e-4,
    `${name}: ${bodies.length} bodies at the last frame where the trajectory puts them (max deviation ${worst.toExponential(2)})`);

  // A particle: its colour is drawn where its position projects, at the
  // last frame, and no longer where it started.
  const particles = await page.evaluate(() => {
    const d = JSON.parse(document.getElementById('hamilton-data').textContent);
    return d.bodies.map((b, i) => [b, i]).filter(([b]) => b.type === 'particle').map(([b, i]) => ({
      i, colour: b.visuals[0].colour, first: d.frames.poses.slice(7 * i, 7 * i + 3) }));
  });
  for (const p of particles) {
    const near = async (point) => page.evaluate(([pt, colour]) => {
      const h = window.hamiltonPlayer, [x, y] = h.project(pt);
      let best = 1e9;
      for (let dy = -3; dy <= 3; ++dy)
        for (let dx = -3; dx <= 3; ++dx) {
          const c = h.pixel(x + dx, y + dy);
          // Shading scales the colour: compare its direction in RGB.
          const n = Math.hypot(c[0], c[1], c[2]) || 1, m = Math.hypot(...colour.slice(0, 3));
          best = Math.min(best, Math.hypot(c[0] / n - colour[0] / m, c[1] / n - colour[1] / m, c[2] / n - colour[2] / m));
        }
      return { at: [x, y], distance: best };
    }, [point, p.colour]);
    const last = await page.evaluate(([k]) => window.hamiltonPlayer.bodyPoint(k), [p.i]);
    const here = await near(last), there = await near(p.first);
    check(here.distance < 0.15, `${name}: particle colour drawn at its projected last position (${here.at.map(Math.round)}), colour distance ${here.distance.toFixed(3)}`);
    const apart = Math.hypot(here.at[0] - there.at[0], here.at[1] - there.at[1]);
    if (apart > 20) check(there.distance > 0.15, `${name}: and not at its start (${there.at.map(Math.round)}, ${apart.toFixed(0)} px away), colour distance ${there.distance.toFixed(3)}`);
  }

  const shot = join(shots, `${name}.png`);
  await page.screenshot({ path: shot });
  check(existsSync(shot), `${name}: screenshot ${shot}`);
  check(consoleErrors.length === 0, `${name}: no console errors ${JSON.stringify(consoleErrors)}`);
  check(requests.length === 0, `${name}: no network requests ${JSON.stringify(requests)}`);
  check(dialogs.length === 0 && state.images === 0, `${name}: the page ran no code from the model (dialogs ${dialogs.length}, <img> ${state.images})`);
  if (name.startsWith('escape')) {
    const texts = await page.evaluate(() => Array.from(document.querySelectorAll('#labels div')).map((d) => d.textContent));
    check(texts.some((t) => t.includes('</script><img')) && state.title.includes('</script><img src=x onerror=alert(1)>'),
      `${name}: the hostile names show as text (title ${JSON.stringify(state.title)})`);
  }
  await context.close();
}
await browser.close();
console.log(`${passed} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
