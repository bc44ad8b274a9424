// Debian's Chromium, headless, driven by playwright-core: shared by the viewer's browser test
// and tools/viewer_screenshot.mjs. The flags keep Chromium off the network (these machines have
// none, and a viewer page must need none) and let it render WebGL in software (SwiftShader).
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
export const { chromium } = require('playwright-core');
export const { PNG } = require('pngjs');

export const CHROMIUM = process.env.ALLMIN_CHROMIUM || '/usr/bin/chromium';

export function launchChromium() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--disable-default-apps', '--no-first-run', '--disable-quic',
    ],
  });
}

// Opens a viewer page from file:// and waits until it has drawn its first frame.
export async function openViewer(browser, file, viewport = { width: 1100, height: 700 }) {
  const page = await browser.newPage({ viewport });
  const log = { errors: [], requests: [] };
  page.on('console', (m) => {
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(e.message));
  page.on('request', (r) => log.requests.push(r.url()));
  const url = `file://${file}`;
  const start = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 60000 });
  log.loadSeconds = (Date.now() - start) / 1000;
  log.foreignRequests = () => log.requests.filter((u) => u !== url);
  return { page, log };
}
