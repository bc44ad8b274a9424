// A PNG of an `allmin view` page at a given time and preset view (the README's screenshot):
//   node tools/viewer_screenshot.mjs VIEW.html OUT.png [--time T] [--view front|side|top]
//        [--colour activity|force] [--curve q:<index>|a:<index>|f:<index>] [--size 1100x700]
import { launchChromium, openViewer } from '../viewer/browser.mjs';
import path from 'node:path';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && i + 1 < args.length ? args.splice(i, 2)[1] : fallback;
};
const time = Number(option('time', '0'));
const view = option('view', 'front');
const colour = option('colour', 'activity');
const curve = option('curve', '');
const [width, height] = option('size', '1100x700').split('x').map(Number);
if (args.length !== 2 || !Number.isFinite(time) || !(width > 0 && height > 0)) {
  console.error('usage: node tools/viewer_screenshot.mjs VIEW.html OUT.png [--time T] [--view front|side|top] [--colour activity|force] [--curve q:N] [--size WxH]');
  process.exit(2);
}
const browser = await launchChromium();
try {
  const { page, log } = await openViewer(browser, path.resolve(args[0]), { width, height });
  await page.evaluate(
    ([t, v, c, k]) => {
      const viewer = window.allminViewer;
      viewer.presetView(v);
      viewer.setColourMode(c);
      if (k) viewer.showCurve(k);
      viewer.setTime(t);
    },
    [time, view, colour, curve],
  );
  await page.screenshot({ path: args[1] });
  if (log.errors.length) throw new Error(`the page reported errors: ${log.errors.join(' | ')}`);
  console.log(`screenshot: ${path.resolve(args[1])}`);
} finally {
  await browser.close();
}
