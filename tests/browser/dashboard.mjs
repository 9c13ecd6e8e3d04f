// Browser scenarios for the dragfleet dashboard, run by server/tests/browser.rs against a real,
// seeded server: node dashboard.mjs BASE_URL ARTIFACT_DIR SCENARIO
//
// playwright-core drives Debian's chromium (DRAGFLEET_CHROMIUM, default /usr/bin/chromium),
// headless, at 1366×768 in a non-UTC time zone (the dashboard must still show UTC).
// Scenarios: pages, upload, approve, errors. Exit status 0 when the scenario passed.

import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const [base, artifacts, scenario] = process.argv.slice(2);
if (!base || !artifacts || !scenario) {
  console.error('usage: node dashboard.mjs BASE_URL ARTIFACT_DIR pages|upload|approve|errors');
  process.exit(2);
}
const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
mkdirSync(artifacts, { recursive: true });

function log(...a) {
  console.log(`[${scenario}]`, ...a);
}

function assert(cond, message) {
  if (!cond) throw new Error(`assertion failed: ${message}`);
}

/** Collect console errors, page errors and failed requests of a page. */
function watch(page) {
  const problems = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push({ kind: 'console', text: m.text(), url: m.location().url || '' });
  });
  page.on('pageerror', (e) => problems.push({ kind: 'pageerror', text: String(e && e.stack ? e.stack : e) }));
  page.on('requestfailed', (r) => problems.push({ kind: 'requestfailed', text: `${r.url()} ${r.failure()?.errorText}`, url: r.url() }));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push({ kind: 'http', text: `${r.status()} ${r.request().method()} ${r.url()}`, url: r.url(), status: r.status() });
  });
  return problems;
}

/** Fail on any collected problem not matched by one of `allow` (regexes on the text). */
function expectClean(problems, allow = []) {
  const bad = problems.filter((p) => !allow.some((re) => re.test(`${p.kind} ${p.text} ${p.url || ''}`)));
  assert(!bad.length, `unexpected browser errors:\n${bad.map((p) => `  ${p.kind}: ${p.text}`).join('\n')}`);
}

async function ready(page, name) {
  await page.waitForSelector(`main[data-page="${name}"][data-ready="true"]`, { timeout: 30000 });
}

async function shot(page, name) {
  const path = join(artifacts, `${name}.png`);
  await page.screenshot({ path, fullPage: true });
  log('screenshot', path);
}

/** Every form control has an accessible name; every button has a name. */
async function checkLabels(page) {
  const unlabelled = await page.evaluate(() => {
    const bad = [];
    for (const el of document.querySelectorAll('input, select, textarea')) {
      const named = (el.labels && el.labels.length) || el.getAttribute('aria-label') || el.getAttribute('aria-labelledby');
      if (!named && el.type !== 'hidden') bad.push(el.outerHTML.slice(0, 80));
    }
    for (const el of document.querySelectorAll('button')) {
      if (!(el.textContent.trim() || el.getAttribute('aria-label'))) bad.push(el.outerHTML.slice(0, 80));
    }
    return bad;
  });
  assert(!unlabelled.length, `controls without a label: ${unlabelled.join(', ')}`);
}

async function noErrorBoxes(page) {
  const errors = await page.locator('main .error').allTextContents();
  assert(!errors.length, `the page shows errors: ${errors.join(' | ')}`);
}

async function newPage(browser) {
  const context = await browser.newContext({
    viewport: { width: 1366, height: 768 },
    timezoneId: 'America/New_York',
    locale: 'en-US',
    acceptDownloads: true,
  });
  const page = await context.newPage();
  page.setDefaultTimeout(20000);
  return { context, page, problems: watch(page) };
}

const PAGES = [
  { name: 'fleet', link: 'Fleet', min: { 'table tbody tr': 4, canvas: 1 } },
  { name: 'formation', link: 'Formation', min: { 'table tbody tr': 2, canvas: 5 } },
  { name: 'plan', link: 'Plan', min: { 'table tbody tr': 1, canvas: 1 } },
  { name: 'tracking', link: 'Tracking upload', min: { textarea: 1 } },
  { name: 'jobs', link: 'Jobs', min: {} },
  { name: 'feasibility', link: 'Feasibility', min: { canvas: 1 } },
];

const scenarios = {
  /** Every page through the navigation, no console errors, labelled controls, a screenshot each. */
  async pages(browser) {
    const { page, problems } = await newPage(browser);
    await page.goto(`${base}/`);
    await ready(page, 'fleet');
    // Keyboard: the first Tab reaches the skip link, with a visible focus style.
    await page.keyboard.press('Tab');
    const focus = await page.evaluate(() => ({ cls: document.activeElement.className, outline: getComputedStyle(document.activeElement).outlineStyle }));
    assert(focus.cls === 'skip' && focus.outline !== 'none', `first Tab focuses the skip link visibly (${JSON.stringify(focus)})`);
    for (const p of PAGES) {
      await page.getByRole('navigation', { name: 'Pages' }).getByRole('link', { name: p.link, exact: true }).click();
      await ready(page, p.name);
      const title = await page.locator('main h1').textContent();
      log(`page ${p.name}: "${title}"`);
      await noErrorBoxes(page);
      await checkLabels(page);
      for (const [sel, n] of Object.entries(p.min)) {
        const count = await page.locator(`main ${sel}`).count();
        assert(count >= n, `${p.name}: at least ${n} × ${sel}, found ${count}`);
      }
      const current = await page.locator('nav a[aria-current="page"]').textContent();
      assert(current.trim() === p.link, `${p.name}: the nav marks the current page (${current})`);
      await shot(page, p.name);
    }
    // Times are UTC although the browser runs in New York.
    await page.goto(`${base}/#/formation`);
    await ready(page, 'formation');
    const text = await page.locator('main').textContent();
    assert(/\d{4}-\d\d-\d\d \d\d:\d\d:\d\d UTC/.test(text), 'times are shown as UTC');
    // Hover: the legend shows values under the cursor.
    const plot = page.locator('main .uplot .u-over').first();
    await plot.scrollIntoViewIfNeeded();
    const box = await plot.boundingBox();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5, { steps: 5 });
    const legend = await page.locator('main .uplot').first().locator('.u-legend').textContent();
    assert(/UTC/.test(legend) && /deg/.test(legend), `hover shows time and values with units (${legend.slice(0, 120)})`);
    // Zoom with the keyboard-reachable button, then reset.
    await page.getByRole('button', { name: /^Zoom in: Δθ/ }).click();
    await page.getByRole('button', { name: /^Reset zoom: Δθ/ }).click();
    await page.setViewportSize({ width: 1366, height: 768 });
    await page.screenshot({ path: join(artifacts, 'formation-viewport.png') });
    // Direct loads of each page by address work too (bookmarks).
    for (const p of PAGES) {
      await page.goto(`${base}/#/${p.name}`);
      await ready(page, p.name);
      await noErrorBoxes(page);
    }
    expectClean(problems);
  },

  /** A TLE pasted into the form is counted; again it is a duplicate; a file upload reports each record. */
  async upload(browser) {
    const { page, problems } = await newPage(browser);
    await page.goto(`${base}/#/tracking`);
    await ready(page, 'tracking');
    const iss = readFileSync(join(root, 'scenarios/data/iss.tle'), 'utf8');
    const textarea = page.getByLabel('Tracking data (TLE/3LE, OMM, OEM or GPS JSON)');
    await textarea.fill(iss);
    await page.getByRole('button', { name: 'Upload' }).click();
    await page.locator('#tracking-summary', { hasText: '1 accepted' }).waitFor();
    assert((await page.locator('#tracking-report tbody tr').count()) === 1, 'one row for one record');
    assert(/accepted/.test(await page.locator('#tracking-report tbody tr').first().textContent()), 'the row says accepted');
    log('first upload: 1 accepted');
    await page.getByRole('button', { name: 'Upload' }).click();
    await page.locator('#tracking-summary', { hasText: '1 duplicate' }).waitFor();
    log('second upload: 1 duplicate');
    // A broken checksum is rejected with the reason.
    await textarea.fill(iss.replace('0  2927', '0  2928'));
    await page.getByRole('button', { name: 'Upload' }).click();
    await page.locator('#tracking-summary', { hasText: '1 rejected' }).waitFor();
    const reason = await page.locator('#tracking-report tbody tr').first().textContent();
    assert(/checksum/i.test(reason), `the rejection gives the reason (${reason})`);
    log('bad checksum: rejected,', reason.trim().slice(0, 100));
    // A file: seven public element sets, one of which (the ISS) matches a satellite.
    await page.getByLabel('Or choose a file').setInputFiles(join(root, 'server/tests/data/tracking/sample.tle'));
    await page.locator('#tracking-report', { hasText: 'Loaded sample.tle' }).waitFor();
    await page.getByRole('button', { name: 'Upload' }).click();
    await page.locator('#tracking-summary', { hasText: '1 accepted, 0 duplicate, 6 rejected' }).waitFor();
    assert((await page.locator('#tracking-report tbody tr').count()) === 7, 'seven rows');
    assert(/no satellite with/.test(await page.locator('#tracking-report').textContent()), 'unknown satellites are named as the reason');
    await shot(page, 'tracking-report');
    // The fleet now shows the ISS tracking (from 2018: stale).
    await page.getByRole('link', { name: 'Fleet', exact: true }).click();
    await ready(page, 'fleet');
    const row = page.locator('main table tbody tr', { hasText: 'ISS (ZARYA)' });
    const rowText = await row.textContent();
    assert(/2018-05-15/.test(rowText) && /stale/.test(rowText), `the fleet shows the new, stale tracking (${rowText})`);
    expectClean(problems);
  },

  /** alice drafted the command plan (seeded); alice cannot approve it, bob approves and exports it. */
  async approve(browser) {
    const { page, problems } = await newPage(browser);
    await page.goto(`${base}/`);
    await ready(page, 'fleet');
    const operator = page.getByLabel('Operator');
    // A name the server would refuse is explained before anything is sent.
    await operator.fill('Jane Doe');
    await page.locator('#operator-note', { hasText: 'no spaces' }).waitFor();
    await operator.fill('alice');
    await page.getByRole('link', { name: 'Plan', exact: true }).click();
    await ready(page, 'plan');
    await page.locator('#command-plan-state', { hasText: 'draft' }).waitFor();
    await page.getByRole('button', { name: 'Approve' }).click();
    await page.locator('#command-plan-status', { hasText: 'A second operator must approve' }).waitFor();
    log('alice cannot approve her own draft');
    await operator.fill('bob');
    await page.getByRole('button', { name: 'Approve' }).click();
    await page.locator('#command-plan-state', { hasText: 'approved' }).waitFor();
    await page.locator('#command-plan-status', { hasText: 'approved by bob' }).waitFor();
    log('approved by bob');
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export JSON' }).click()]);
    const file = join(artifacts, `exported-${download.suggestedFilename()}`);
    await download.saveAs(file);
    const exported = JSON.parse(readFileSync(file, 'utf8'));
    assert(exported && typeof exported === 'object', 'the export is JSON');
    log('exported', file);
    await page.locator('#command-plan-state', { hasText: 'exported' }).waitFor();
    // CSV after export re-downloads (GET).
    const [csv] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download CSV again' }).click()]);
    const csvFile = join(artifacts, `exported-${csv.suggestedFilename()}`);
    await csv.saveAs(csvFile);
    assert(readFileSync(csvFile, 'utf8').split('\n').length > 2, 'the CSV has rows');
    const audit = await page.locator('section[aria-labelledby="s-audit-trail"]').textContent();
    assert(/bob/.test(audit) && /alice/.test(audit), `the audit trail names both operators (${audit.slice(0, 300)})`);
    await shot(page, 'plan-exported');
    expectClean(problems);
  },

  /** carol queues a re-plan on the Jobs page; the list follows it to its outcome, a new plan. */
  async jobs(browser) {
    const { page, problems } = await newPage(browser);
    await page.goto(`${base}/`);
    await ready(page, 'fleet');
    await page.getByLabel('Operator').fill('carol');
    await page.getByRole('link', { name: 'Jobs', exact: true }).click();
    await ready(page, 'jobs');
    const next = await page.locator('section[aria-labelledby="s-next-scheduled-runs"]').textContent();
    assert(/iss-line/.test(next) && /UTC/.test(next), `the next runs are listed (${next.slice(0, 200)})`);
    await page.getByRole('button', { name: 'Queue a re-plan now' }).click();
    await page.locator('#queue-status', { hasText: 'queued' }).waitFor();
    log(await page.locator('#queue-status').textContent());
    // The list refreshes itself while the job is pending.
    const row = page.locator('section[aria-labelledby="s-recent-runs"] tbody tr').first();
    await row.filter({ hasText: 'succeeded' }).waitFor({ timeout: 60000 });
    const text = await row.textContent();
    assert(/Re-plan/.test(text) && /manual/.test(text) && /plan #2/.test(text), `the run shows its kind, reason and plan (${text})`);
    log('job row:', text.trim().slice(0, 160));
    await shot(page, 'jobs-after-run');
    await page.getByRole('link', { name: 'plan #2' }).click();
    await ready(page, 'plan');
    await page.locator('section[aria-labelledby="s-plan-2"]').waitFor();
    expectClean(problems);
  },

  /** Problems (validation, not found, server down) are shown in words, never a blank page. */
  async errors(browser) {
    const { page, problems } = await newPage(browser);
    await page.goto(`${base}/#/feasibility?altitude_km=-3&inclination_deg=51.5`);
    await ready(page, 'feasibility');
    const err = page.locator('main .error').first();
    await err.waitFor();
    const text = await err.textContent();
    assert(/Invalid request field/.test(text) && /altitude_km/.test(text), `a validation problem names title and field (${text})`);
    log('validation:', text.trim().slice(0, 120));
    // The server unreachable for one resource: the page says so.
    await page.route('**/api/v1/formations', (r) => r.abort('connectionrefused'));
    await page.goto(`${base}/#/formation`);
    await ready(page, 'formation');
    const down = await page.locator('main .error').first().textContent();
    assert(/Server unreachable/.test(down), `an unreachable server is named (${down})`);
    await page.unroute('**/api/v1/formations');
    // An internal error answer keeps its title and detail.
    await page.route('**/api/v1/formations', (r) =>
      r.fulfill({
        status: 500,
        contentType: 'application/problem+json',
        body: JSON.stringify({ type: 'urn:dragfleet:problem:internal', title: 'Internal error', status: 500, detail: 'the server failed to complete the request; the cause is in its log' }),
      })
    );
    await page.goto(`${base}/#/plan`);
    await ready(page, 'plan');
    const internal = await page.locator('main .error').first().textContent();
    assert(/Internal error/.test(internal) && /cause is in its log/.test(internal), `a 500 problem is shown in words (${internal})`);
    await page.unroute('**/api/v1/formations');
    await shot(page, 'error');
    // A page that does not exist falls back to the fleet.
    await page.goto(`${base}/#/nowhere`);
    await ready(page, 'fleet');
    expectClean(problems, [
      /feasibility\?altitude_km=-3/,
      /status of 400/,
      /api\/v1\/formations/,
      /ERR_CONNECTION_REFUSED|ERR_FAILED/,
      /status of 500/,
    ]);
  },
};

const run = scenarios[scenario];
if (!run) {
  console.error(`no scenario ${scenario}; have ${Object.keys(scenarios).join(', ')}`);
  process.exit(2);
}
const started = Date.now();
const browser = await chromium.launch({
  executablePath: process.env.DRAGFLEET_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-background-networking'],
});
let failed = false;
try {
  log(`chromium ${browser.version()}, playwright-core ${JSON.parse(readFileSync(join(root, 'tests/browser/node_modules/playwright-core/package.json'), 'utf8')).version}`);
  await run(browser);
  log(`passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (e) {
  failed = true;
  console.error(`[${scenario}] FAILED: ${e.stack || e}`);
  try {
    const pages = browser.contexts().flatMap((c) => c.pages());
    if (pages.length) {
      const p = pages[pages.length - 1];
      await p.screenshot({ path: join(artifacts, `failure-${scenario}.png`), fullPage: true });
      writeFileSync(join(artifacts, `failure-${scenario}.html`), await p.content());
      console.error(`[${scenario}] failure screenshot and DOM in ${artifacts}`);
    }
  } catch {
    // The browser itself may be gone.
  }
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
