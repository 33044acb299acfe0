#!/usr/bin/env node
// The viewer in headless Chromium (docs/viewer.md, "Tests"): for each .glb,
// a local static server serves the repository and the file, Chromium opens
// viewer/?model=..., waits for data-loaded, and the screenshots must show the
// seat's and the body's colours: the body's skin and the seat's neutral
// colour in the 3/4 view; with the body hidden, the seat in its colours, its
// pressure colours among them, and no skin; with the seat hidden, skin and
// none of the seat's colour, and from below the body's pressure colours. The
// metrics panel must show the file's figures, the legend its scale. Exits 1
// on the first failure.
// usage: node tools/viewer_test.mjs FILE.glb... [--screenshots DIR]
//        (CHROMIUM=/path/to/chromium; default /usr/bin/chromium)
import { mkdtemp, rm, writeFile, mkdir } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { readGlb } from './glb.mjs';
import { serve } from './serve.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const shotsAt = args.indexOf('--screenshots');
const shots = shotsAt >= 0 ? resolve(args[shotsAt + 1]) : null;
const files = args.filter((a, i) => a !== '--screenshots' && (shotsAt < 0 || i !== shotsAt + 1));
if (files.length === 0) {
  console.error('usage: node tools/viewer_test.mjs FILE.glb... [--screenshots DIR]');
  process.exit(2);
}
// The flags the closed network needs (no background connections), a fresh
// profile each run, software WebGL (SwiftShader) without a GPU.
const FLAGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
               '--disable-background-networking', '--disable-component-update', '--disable-sync',
               '--enable-unsafe-swiftshader', '--use-angle=swiftshader'];

function fail(message) {
  throw new Error(message);
}

// Pixel classes by hue and saturation, which lighting leaves nearly alone:
// the body's skin (200, 170, 140: hue 30, saturation 0.30), the seat's
// neutral (182, 190, 204: hue 218, saturation 0.11) and the viridis ramp of
// the pressure (saturation above 0.4, hue 45 to 300: yellow through green
// and blue to purple).
function classify(r, g, b) {
  const max = Math.max(r, g, b), min = Math.min(r, g, b);
  if (max < 25) return 'dark';
  const s = (max - min) / max;
  let h = 0;
  if (max !== min) {
    if (max === r) h = (60 * ((g - b) / (max - min)) + 360) % 360;
    else if (max === g) h = 60 * ((b - r) / (max - min)) + 120;
    else h = 60 * ((r - g) / (max - min)) + 240;
  }
  if (s >= 0.4 && h >= 45 && h <= 300) return 'pressure';
  if (s >= 0.18 && s <= 0.42 && h >= 18 && h <= 42) return 'skin';
  if (s >= 0.06 && s <= 0.17 && h >= 205 && h <= 232) return 'seat';
  return 'other';
}

function census(png, box) {
  const counts = { pressure: 0, skin: 0, seat: 0, other: 0, dark: 0, total: 0 };
  for (let y = Math.ceil(box.y); y < Math.floor(box.y + box.height); ++y) {
    for (let x = Math.ceil(box.x); x < Math.floor(box.x + box.width); ++x) {
      const i = 4 * (y * png.width + x);
      ++counts[classify(png.data[i], png.data[i + 1], png.data[i + 2])];
      ++counts.total;
    }
  }
  return counts;
}

const share = (c, kind) => c[kind] / c.total;

async function shoot(page, name, stem) {
  const bytes = await page.screenshot();
  if (shots) await writeFile(join(shots, `${stem}_${name}.png`), bytes);
  const box = await page.locator('#view canvas').boundingBox();
  return census(PNG.sync.read(bytes), box);
}

async function check(page, url, glb, file) {
  await page.goto(`${url}/viewer/?model=/models/${encodeURIComponent(basename(file))}`);
  await page.waitForFunction(() => document.body.dataset.loaded === 'true' || document.body.dataset.error,
                             null, { timeout: 60000 });
  const error = await page.evaluate(() => document.body.dataset.error);
  if (error) fail(`${file}: the viewer could not load it: ${error}`);
  const stem = basename(file, '.glb');
  const m = glb.seat.metrics;
  const panel = await page.locator('#metrics').innerText();
  for (const text of [`${(100 * m.supported_weight_share).toFixed(1)} %`,
                      `${m.contact_peak_pressure_kpa.toFixed(2)} kPa`,
                      `${m.contact_mean_pressure_kpa.toFixed(2)} kPa`,
                      glb.seat.validity.valid ? 'valid' : glb.seat.validity.words]) {
    if (!panel.includes(text)) fail(`${file}: the metrics panel lacks "${text}":\n${panel}`);
  }
  const ticks = await page.locator('#legend-ticks').innerText();
  for (const kpa of glb.seat.colour_scale.ticks_kpa)
    if (!ticks.includes(String(kpa))) fail(`${file}: the legend lacks the tick ${kpa} kPa`);

  const both = await shoot(page, 'both', stem);
  await page.locator('#show-body').uncheck();
  const seatOnly = await shoot(page, 'seat', stem);
  await page.locator('#show-body').check();
  await page.locator('#show-seat').uncheck();
  const bodyOnly = await shoot(page, 'body', stem);
  await page.locator('#views button[data-view="below"]').click();
  const bodyBelow = await shoot(page, 'body_below', stem);
  await page.locator('#show-seat').check();
  await page.locator('#views button[data-view="front-left"]').click();

  const row = (c) => ['skin', 'seat', 'pressure'].map((k) => `${k} ${(100 * share(c, k)).toFixed(2)} %`).join(', ');
  console.log(`${file}:\n  3/4 view: ${row(both)}\n  seat alone: ${row(seatOnly)}\n` +
              `  body alone: ${row(bodyOnly)}\n  body alone from below: ${row(bodyBelow)}`);
  const expect = (ok, what) => ok || fail(`${file}: ${what}`);
  expect(share(both, 'skin') > 0.01, 'no body skin in the 3/4 view');
  expect(share(both, 'seat') > 0.002, "none of the seat's neutral colour in the 3/4 view");
  expect(share(seatOnly, 'skin') < 0.001, 'skin with the body hidden');
  expect(share(seatOnly, 'seat') + share(seatOnly, 'pressure') > 0.01, 'no seat with the body hidden');
  expect(share(seatOnly, 'pressure') > 0.002, "none of the seat's pressure colours with the body hidden");
  expect(share(bodyOnly, 'seat') < 0.001, "the seat's neutral colour with the seat hidden");
  expect(share(bodyOnly, 'skin') > 0.01, 'no body skin with the seat hidden');
  expect(share(bodyBelow, 'seat') < 0.001, "the seat's neutral colour from below, the seat hidden");
  expect(share(bodyBelow, 'pressure') > 0.002, "none of the body's pressure colours from below");
}

async function main() {
  const models = await mkdtemp(join(tmpdir(), 'seat-viewer-models-'));
  const profile = await mkdtemp(join(tmpdir(), 'seat-viewer-profile-'));
  if (shots) await mkdir(shots, { recursive: true });
  const glbs = [];
  for (const file of files) {
    glbs.push(await readGlb(file));
    await writeFile(join(models, basename(file)), await (await import('node:fs/promises')).readFile(file));
  }
  const server = await serve({ '/': root, '/models/': models });
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: FLAGS,
    viewport: { width: 1200, height: 800 },
  });
  try {
    const page = browser.pages()[0] ?? (await browser.newPage());
    const log = [];
    page.on('console', (msg) => log.push(`${msg.type()}: ${msg.text()}`));
    page.on('pageerror', (e) => log.push(`page error: ${e.message}`));
    for (let i = 0; i < files.length; ++i) {
      if (!glbs[i].seat) fail(`${files[i]}: no seat extras: not written by seat generate --glb`);
      try {
        await check(page, server.url, glbs[i], files[i]);
      } catch (e) {
        if (log.length) console.error(log.join('\n'));
        throw e;
      }
    }
  } finally {
    await browser.close();
    await server.close();
    await rm(models, { recursive: true, force: true });
    await rm(profile, { recursive: true, force: true });
  }
  console.log(`viewer_test: ${files.length} files shown, colours checked`);
}

main().catch((e) => {
  console.error(`viewer_test: ${e.message}`);
  process.exit(1);
});
