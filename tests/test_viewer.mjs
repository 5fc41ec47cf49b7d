// The page `blockplan view` writes, in headless Chromium (Debian's, driven by playwright-core from
// apps/viewer/node_modules): for each assembly, plan it, export its glTF and pass it through Khronos'
// validator (no error, no warning), write the page, open it from disk, and check
// that it loads without console errors, draws the assembly (pixels on a screenshot of the canvas) at
// step 0, jumps to the last step when that step is clicked in the list (the picture changes, the
// list and the slider follow), and plays. Prints the frame rate it saw (not asserted: performance is
// the benchmarks' business). Ends with doctest's summary line, which scripts/count-tests reads.
//
// Usage: node tests/test_viewer.mjs BLOCKPLAN_EXE SOURCE_ROOT TMP_DIR [CASE...]
// With BLOCKPLAN_VIEWER_SHOTS=DIR it also saves DIR/CASE.png, the page halfway through its middle step.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import zlib from 'node:zlib';

const [exe, root, tmp, ...only] = process.argv.slice(2);
const require = createRequire(path.join(root, 'apps/viewer/package.json'));
const { chromium } = require('playwright-core');
const gltfValidator = require('gltf-validator');  // Khronos' reference validator
const background = [0xf3, 0xf3, 0xf1];  // the viewer's scene background (apps/viewer/viewer.js)

// name → how to get the assembly (a path, or a generator run into tmp)
const cases = {
  'motor-driver': { assembly: path.join(root, 'data/motor_driver') },
  'module-box': { assembly: path.join(root, 'data/module_box') },
  // real CAD with six turn-overs
  'cube-frame': { assembly: path.join(root, 'data/real-cad/cube-frame') },
  'module-grid-1000': { generate: ['module-grid', '--parts', '1000'] },
};

/// The RGBA pixels of an 8-bit RGB or RGBA PNG (what Chromium's screenshots are).
function decodePng(buffer) {
  let at = 8, width = 0, height = 0, colour = 0;
  const idat = [];
  while (at < buffer.length) {
    const length = buffer.readUInt32BE(at), type = buffer.toString('latin1', at + 4, at + 8);
    const body = buffer.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0), height = body.readUInt32BE(4), colour = body[9];
      if (body[8] !== 8 || (colour !== 2 && colour !== 6) || body[12] !== 0) throw new Error('unexpected PNG layout');
    } else if (type === 'IDAT') idat.push(body);
    at += 12 + length;
  }
  const channels = colour === 6 ? 4 : 3, stride = width * channels;
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const out = Buffer.alloc(width * height * 4);
  let previous = Buffer.alloc(stride), row = Buffer.alloc(stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? row[x - channels] : 0, b = previous[x], c = x >= channels ? previous[x - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const predictor = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      row[x] = (line[x] + predictor) & 255;
    }
    for (let x = 0; x < width; ++x)
      for (let k = 0; k < 4; ++k) out[(y * width + x) * 4 + k] = k < channels ? row[x * channels + k] : 255;
    [previous, row] = [row, previous];
  }
  return { width, height, pixels: out };
}

/// Fraction of pixels that are not the background, and of pixels that differ from `other`.
function coverage(image, other) {
  let drawn = 0, changed = 0;
  const n = image.width * image.height;
  for (let i = 0; i < n; ++i) {
    const p = image.pixels.subarray(4 * i, 4 * i + 3);
    if (Math.abs(p[0] - background[0]) + Math.abs(p[1] - background[1]) + Math.abs(p[2] - background[2]) > 12) ++drawn;
    if (other) {
      const q = other.pixels.subarray(4 * i, 4 * i + 3);
      if (Math.abs(p[0] - q[0]) + Math.abs(p[1] - q[1]) + Math.abs(p[2] - q[2]) > 12) ++changed;
    }
  }
  return { drawn: drawn / n, changed: changed / n };
}

function check(condition, message) {
  if (!condition) throw new Error(message);
}

function blockplan(...args) {
  return execFileSync(exe, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

async function runCase(browser, name, spec) {
  const dir = path.join(tmp, 'viewer', name);
  fs.mkdirSync(dir, { recursive: true });
  let assembly = spec.assembly;
  if (spec.generate) {
    assembly = path.join(dir, 'assembly');
    blockplan('generate', ...spec.generate, '--out', assembly, '-q');
  }
  const plan = path.join(dir, 'plan.json'), html = path.join(dir, 'plan.html');
  blockplan('plan', assembly, '--out', plan, '--digs', 'none', '-q');
  blockplan('view', assembly, plan, '--out', html, '-q');
  const steps = JSON.parse(fs.readFileSync(plan, 'utf8')).steps.length;

  // the glTF file as any tool reads it: Khronos' validator finds no error and no warning
  const glb = path.join(dir, 'plan.glb');
  blockplan('export', assembly, plan, '--gltf', glb, '-q');
  const report = await gltfValidator.validateBytes(new Uint8Array(fs.readFileSync(glb)));
  const issues = report.issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code} at ${m.pointer}: ${m.message}`);
  check(report.issues.numErrors === 0 && report.issues.numWarnings === 0, 'glTF validator: ' + issues.slice(0, 5).join('; '));

  const page = await browser.newPage({ viewport: { width: 1100, height: 720 } });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push('console error: ' + m.text()); });
  page.on('pageerror', (e) => problems.push('page error: ' + e.message));
  page.on('requestfailed', (r) => problems.push('request failed: ' + r.url()));
  try {
    const opened = Date.now();
    await page.goto('file://' + html);
    await page.waitForFunction(() => window.blockplanViewer && (window.blockplanViewer.ready || window.blockplanViewer.errors.length),
      null, { timeout: 120000 });
    const loaded = (Date.now() - opened) / 1000;
    const state = await page.evaluate(() => window.blockplanViewer);
    check(state.ready && !state.errors.length, 'the viewer failed: ' + state.errors.join('; '));
    check(state.steps === steps && state.step === 0, `the page starts at step ${state.step} of ${state.steps}, not 0 of ${steps}`);
    await page.waitForFunction((f) => window.blockplanViewer.frames > f + 2, state.frames);
    const canvas = page.locator('#canvas');
    const first = decodePng(await canvas.screenshot());
    const atStart = coverage(first);
    check(atStart.drawn > 0.02, `step 0: only ${(100 * atStart.drawn).toFixed(2)} % of the canvas is drawn`);

    await page.locator('#steps li').last().click();
    await page.waitForFunction((k) => window.blockplanViewer.step === k, steps - 1, { timeout: 10000 });
    const frames = await page.evaluate(() => window.blockplanViewer.frames);
    await page.waitForFunction((f) => window.blockplanViewer.frames > f + 2, frames);
    const last = decodePng(await canvas.screenshot());
    const atEnd = coverage(last, first);
    check(atEnd.drawn > 0.02, `last step: only ${(100 * atEnd.drawn).toFixed(2)} % of the canvas is drawn`);
    check(atEnd.changed > 0.005, `the last step looks like step 0 (${(100 * atEnd.changed).toFixed(2)} % of pixels differ)`);
    check(await page.locator('#steps li.current').count() === 1 &&
          await page.locator('#steps li').last().evaluate((li) => li.classList.contains('current')),
          'the clicked step is not the one marked current');
    check(await page.locator('#slider').inputValue() === String(steps - 1), 'the slider did not follow the jump');
    const caption = await page.locator('#caption').textContent();
    check(caption.startsWith(`Step ${steps} of ${steps}`), `caption: ${caption}`);

    // the frame rate while playing from the start
    await page.evaluate(() => window.blockplanViewer.jump(0));
    await page.locator('#play').click();
    const f0 = await page.evaluate(() => window.blockplanViewer.frames);
    await page.waitForTimeout(2000);
    const f1 = await page.evaluate(() => window.blockplanViewer.frames);
    const played = await page.evaluate(() => window.blockplanViewer.step);
    check(played >= 1 || steps <= 1, `playing for 2 s left the page at step ${played}`);
    check(!problems.length, problems.join('; '));
    if (process.env.BLOCKPLAN_VIEWER_SHOTS) {
      // the README's picture (scripts/pictures): halfway through the middle step's move
      const middle = Math.floor((steps - 1) / 2);
      const times = JSON.parse(fs.readFileSync(html, 'utf8').match(/<script id="blockplan-data" type="application\/json">(.*?)<\/script>/s)[1]).steps[middle];
      await page.evaluate((t) => window.blockplanViewer.seek(t), (times.move + times.end) / 2);
      await page.waitForTimeout(300);
      fs.mkdirSync(process.env.BLOCKPLAN_VIEWER_SHOTS, { recursive: true });
      await page.screenshot({ path: path.join(process.env.BLOCKPLAN_VIEWER_SHOTS, name + '.png') });
    }
    console.log(`${name}: ${steps} steps, loaded in ${loaded.toFixed(1)} s, ${((f1 - f0) / 2).toFixed(0)} frames/s while playing, ` +
      `canvas drawn ${(100 * atStart.drawn).toFixed(0)} % at step 0, ${(100 * atEnd.changed).toFixed(0)} % changed at the last step`);
  } finally {
    await page.close();
  }
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  // software WebGL (SwiftShader): CI machines have no GPU; the rest keeps Chromium off the network
  args: ['--no-sandbox', '--headless', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-sandbox',
         '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
         '--disable-quic'],
});
let passed = 0, failed = 0;
for (const [name, spec] of Object.entries(cases)) {
  if (only.length && !only.includes(name)) continue;
  try {
    await runCase(browser, name, spec);
    ++passed;
  } catch (e) {
    ++failed;
    console.log(`FAILED ${name}: ${e.message}`);
  }
}
await browser.close();
console.log(`[doctest] test cases: ${passed + failed} | ${passed} passed | ${failed} failed | 0 skipped`);
process.exit(failed ? 1 : 0);
