// Opens a report page in headless Chromium (Debian's /usr/bin/chromium, driven
// by playwright-core) and checks what a reader would notice: it loads, every
// image decodes, no console error or page error, no request leaves the page;
// with --verdict-first, the verdict (a heading "What reproduces ..." or "... verdict")
// comes before the first table.
// usage: node check_report.mjs REPORT.html [SCREENSHOT.png] [--verdict-first]
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import { existsSync } from 'node:fs';

const args = process.argv.slice(2);
const verdict_first = args.includes('--verdict-first');
const [page_path, shot] = args.filter(a => a !== '--verdict-first');
if (!page_path || !existsSync(page_path)) {
  console.error(`check_report: no page at ${page_path}`);
  process.exit(2);
}
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
                                        args: ['--no-sandbox'] });
const problems = [];
try {
  const page = await browser.newPage();
  page.on('console', m => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', e => problems.push(`page error: ${e.message}`));
  page.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) problems.push(`network request: ${r.url()}`); });
  const url = pathToFileURL(page_path).href;
  const res = await page.goto(url, { waitUntil: 'load' });
  if (!res || !res.ok()) problems.push(`page did not load: ${res ? res.status() : 'no response'}`);
  const images = await page.$$eval('img', imgs => imgs.map(i => ({ alt: i.alt, ok: i.complete && i.naturalWidth > 0,
                                                                  w: i.naturalWidth, h: i.naturalHeight })));
  for (const i of images) if (!i.ok) problems.push(`image ${i.alt} does not decode`);
  const tables = await page.$$eval('table', t => t.length);
  const title = await page.title();
  console.log(`check_report: "${title}": ${images.length} images (${images.map(i => `${i.alt} ${i.w}x${i.h}`).join(', ')}), ${tables} tables`);
  if (images.length === 0) problems.push('no image in the report');
  if (tables === 0) problems.push('no table in the report');
  if (verdict_first) {
    const order = await page.evaluate(() => {
      const h = [...document.querySelectorAll('h1, h2')].find(e => /what reproduces|verdict/i.test(e.textContent));
      const t = document.querySelector('table');
      if (!h) return 'no verdict heading';
      if (!t) return 'no table';
      return (h.compareDocumentPosition(t) & Node.DOCUMENT_POSITION_FOLLOWING) ? 'ok' : 'the verdict comes after the first table';
    });
    if (order !== 'ok') problems.push(`verdict first: ${order}`);
    else console.log('check_report: the verdict comes before the first table');
  }
  if (shot) await page.screenshot({ path: shot, fullPage: false });
} finally {
  await browser.close();
}
if (problems.length) {
  for (const p of problems) console.error(`check_report: ${p}`);
  process.exit(1);
}
console.log('check_report: PASS');
