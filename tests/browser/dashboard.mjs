// Browser scenarios for the dragfleet dashboard, run by server/tests/browser.rs against a real,
// seeded server: node dashboard.mjs BASE_URL ARTIFACT_DIR SCENARIO
//
// playwright-core drives Debian's chromium (DRAGFLEET_CHROMIUM, default /usr/bin/chromium),
// headless, at 1366×768 in a non-UTC time zone (the dashboard must still show UTC).
// Scenarios: pages, upload, approve, jobs, errors (seeded server); forms, stale, accounts (empty
// server); week, charts (seeded); alarms (seeded, with two satellites' tracking stale). Each signs in through the form first (browser.rs creates the
// people, DRAGFLEET_TEST_PASSWORD); requests outside the page carry DRAGFLEET_TEST_SEEDER_AUTH.
// Exit status 0 when the scenario passed.

import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const [base, artifacts, scenario] = process.argv.slice(2);
if (!base || !artifacts || !scenario) {
  console.error('usage: node dashboard.mjs BASE_URL ARTIFACT_DIR pages|upload|approve|jobs|errors|forms|stale|week|charts|accounts|alarms');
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

/** Every person's password (browser.rs creates alice, bob, dana and ada with it). */
const PASSWORD = process.env.DRAGFLEET_TEST_PASSWORD;
/** `Bearer …` of the seeding service account, for requests made outside the page. */
const SEEDER_AUTH = process.env.DRAGFLEET_TEST_SEEDER_AUTH;
/** Expected: the dashboard asks who is signed in before anyone is (401), and a wrong password (401). */
const SIGNED_OUT = /\b401\b.*\/api\/v1\/session$/;

/**
 * Sign in through the form as `name` (path: where to open the dashboard first; null: the sign-in
 * view is already shown). The page of the address is shown next.
 */
async function signIn(page, name, path = '/', password = PASSWORD) {
  if (path !== null) await page.goto(`${base}${path}`);
  await ready(page, 'sign-in');
  await page.getByLabel('Name', { exact: true }).fill(name);
  await page.getByLabel('Password', { exact: true }).fill(password);
  await page.getByRole('button', { name: 'Sign in', exact: true }).click();
  await page.locator('#session-who', { hasText: name }).waitFor();
  log(`signed in as ${(await page.locator('#session-who').textContent()).trim()}`);
}

async function signOut(page) {
  await page.getByRole('button', { name: 'Sign out', exact: true }).click();
  await ready(page, 'sign-in');
  assert(await page.locator('header nav').isHidden(), 'signed out: no navigation');
  assert(await page.locator('#session').isHidden(), 'signed out: no session area');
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
  // A value the page forgot to format ("null", "undefined", "NaN" standing as a word of its own,
  // as DOM append() writes a missing child) is a bug, not data.
  const leaks = await page.evaluate(() => {
    const out = [];
    const walk = document.createTreeWalker(document.querySelector('main'), NodeFilter.SHOW_TEXT);
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      if (/(^|[\s(:,])(null|undefined|NaN)($|[\s).,;])/.test(n.textContent)) out.push(`${n.parentElement.tagName}: ${n.textContent.trim().slice(0, 80)}`);
    }
    return out;
  });
  assert(!leaks.length, `the page shows unformatted values: ${leaks.join(' | ')}`);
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
  { name: 'week', link: 'Week view', min: { 'table tbody tr': 4, canvas: 3 } },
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
    // Signed out: the sign-in view alone, labelled, with the password manager's hints.
    await page.goto(`${base}/`);
    await ready(page, 'sign-in');
    await checkLabels(page);
    assert(await page.locator('header nav').isHidden(), 'signed out: no navigation');
    assert((await page.locator('main > *').count()) === 1 && (await page.locator('main form#sign-in').count()) === 1, 'signed out: only the sign-in form in <main>');
    assert((await page.getByLabel('Name', { exact: true }).getAttribute('autocomplete')) === 'username', 'autocomplete="username"');
    assert((await page.getByLabel('Password', { exact: true }).getAttribute('autocomplete')) === 'current-password', 'autocomplete="current-password"');
    await shot(page, 'sign-in');
    // A wrong password: the error next to the form, still signed out.
    await page.getByLabel('Name', { exact: true }).fill('alice');
    await page.getByLabel('Password', { exact: true }).fill('not the password at all');
    await page.getByRole('button', { name: 'Sign in', exact: true }).click();
    const wrong = page.locator('form#sign-in #sign-in-error', { hasText: 'The name or the password is wrong.' });
    await wrong.waitFor();
    assert(await page.locator('#session').isHidden(), 'a wrong password signs nobody in');
    const formBox = await page.locator('form#sign-in').boundingBox();
    assert(formBox.x >= 0 && formBox.x + formBox.width <= 1366, `the sign-in form fits the width (${JSON.stringify(formBox)})`);
    await shot(page, 'sign-in-wrong-password');
    log('wrong password: the error is shown in the form');
    await signIn(page, 'alice', null);
    await ready(page, 'fleet');
    // The header: the name and role, Sign out, the navigation; nothing overlapping or clipped.
    const who = (await page.locator('#session-who').textContent()).trim();
    assert(who === 'alice · operator', `the header says who and which role (${who})`);
    assert(await page.locator('nav a[data-page="accounts"]').isHidden(), 'Accounts is in the navigation for admins only');
    const boxes = await page.evaluate(() => {
      const r = (sel) => document.querySelector(sel).getBoundingClientRect().toJSON();
      return { nav: r('header.top nav'), session: r('#session'), brand: r('header.top .brand'), header: r('header.top'), width: document.documentElement.clientWidth };
    });
    const apart = (a, b) => a.right <= b.left || b.right <= a.left || a.bottom <= b.top || b.bottom <= a.top;
    assert(apart(boxes.nav, boxes.session) && apart(boxes.brand, boxes.nav), `header items do not overlap (${JSON.stringify(boxes)})`);
    assert(boxes.session.right <= boxes.width && boxes.session.left >= 0, `the session area is not clipped (${JSON.stringify(boxes.session)})`);
    await page.screenshot({ path: join(artifacts, 'header-signed-in.png'), clip: { x: 0, y: 0, width: 1366, height: Math.ceil(boxes.header.bottom) + 40 } });
    // A reload keeps the session (the cookie); the first Tab then reaches the skip link.
    await page.reload();
    await ready(page, 'fleet');
    assert(((await page.locator('#session-who').textContent()) || '').includes('alice'), 'still signed in after a reload');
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
    assert(/\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ/.test(text), 'times are shown as ISO 8601 UTC with Z');
    assert(!/\d{4}-\d\d-\d\d \d\d:\d\d/.test(text), 'no time without its Z');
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
    // A viewer: every write action's button is disabled and names the role it needs.
    await signOut(page);
    await signIn(page, 'dana', null);
    await page.goto(`${base}/#/plan`);
    await ready(page, 'plan');
    assert(((await page.locator('#session-who').textContent()) || '').trim() === 'dana · viewer', 'dana is a viewer');
    const needs = async (name, role) => {
      const b = page.getByRole('button', { name, exact: true }).first();
      assert(await b.isDisabled(), `a viewer cannot click "${name}"`);
      const title = (await b.getAttribute('title')) || '';
      assert(title.includes(`needs the ${role} role`) && title.includes('dana (viewer)'), `"${name}" says which role it needs (${title})`);
    };
    await needs('Run the planner', 'operator');
    await needs('Create a draft command plan', 'operator');
    await needs('Approve', 'approver');
    assert(/dana \(viewer\): approving a command plan needs the approver role/.test(await page.locator('#command-plan-why').textContent()), 'the plan page says why Approve is disabled');
    await shot(page, 'plan-viewer');
    await page.goto(`${base}/#/fleet`);
    await ready(page, 'fleet');
    await page.locator('#new-satellite > summary').click();
    await needs('Create satellite', 'operator');
    await page.goto(`${base}/#/tracking`);
    await ready(page, 'tracking');
    await needs('Upload', 'operator');
    await page.goto(`${base}/#/jobs`);
    await ready(page, 'jobs');
    await needs('Queue a re-plan now', 'operator');
    log('a viewer sees the write buttons disabled, each naming its role');
    expectClean(problems, [SIGNED_OUT]);
  },

  /** A TLE pasted into the form is counted; again it is a duplicate; a file upload reports each record. */
  async upload(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'alice', '/#/tracking');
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
    const row = page.locator('section[aria-labelledby="s-satellites"] tbody tr', { hasText: 'ISS (ZARYA)' });
    const rowText = await row.textContent();
    assert(/2018-05-15/.test(rowText) && /stale/.test(rowText), `the fleet shows the new, stale tracking (${rowText})`);
    // The upload of only a bad record is refused as a whole (422, its report inside): expected.
    expectClean(problems, [SIGNED_OUT, /status of 422/, /^http 422 POST \S*\/api\/v1\/tracking/]);
  },

  /**
   * alice (operator) drafts a command plan; she cannot approve it (the button is disabled and the
   * page says why: the two-person rule); she signs out, bob (approver) signs in, approves it (her
   * success message is gone) and exports it: it is on board, the one before it replaced; the audit
   * trail names both.
   */
  async approve(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'alice');
    await ready(page, 'fleet');
    await page.getByRole('link', { name: 'Plan', exact: true }).click();
    await ready(page, 'plan');
    // The seeded draft (#3) is alice's: Approve is disabled for her, and says why.
    await page.locator('#command-plan-state', { hasText: 'draft' }).waitFor();
    await page.getByRole('button', { name: 'Create a draft command plan' }).click();
    await page.locator('.flash', { hasText: /Draft command plan #4 created by alice/ }).waitFor();
    await page.locator('#command-plan-state[data-state="draft"]').waitFor();
    const approveButton = page.getByRole('button', { name: 'Approve', exact: true });
    assert(await approveButton.isDisabled(), 'alice cannot approve her own draft');
    assert(/A second person must approve: alice created command plan #4/.test(await page.locator('#command-plan-why').textContent()), 'the page says why (the two-person rule)');
    assert(/two-person rule/.test((await approveButton.getAttribute('title')) || ''), 'the disabled Approve says why in its title');
    for (const b of await page.locator('button[data-format]').all()) assert(await b.isDisabled(), 'a draft cannot be exported');
    log('alice cannot approve her own draft #4');
    await shot(page, 'plan-author-cannot-approve');
    await signOut(page);
    await signIn(page, 'bob', null);
    // Signed in again: the same page, the same command plan.
    await ready(page, 'plan');
    await page.locator('section[aria-labelledby="s-command-plan-4"] #command-plan-state[data-state="draft"]').waitFor();
    assert((await page.locator('#session-who').textContent()).trim() === 'bob · approver', 'bob is an approver');
    await approveButton.click();
    await page.locator('#command-plan-state', { hasText: 'approved' }).waitFor();
    await page.locator('#command-plan-status', { hasText: 'approved by bob' }).waitFor();
    assert((await page.locator('.flash', { hasText: 'Draft command plan #4 created' }).count()) === 0, 'the earlier success message is cleared');
    assert(await approveButton.isDisabled(), 'an approved plan cannot be approved again');
    log('approved by bob');
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export JSON' }).click()]);
    const file = join(artifacts, `exported-${download.suggestedFilename()}`);
    await download.saveAs(file);
    const exported = JSON.parse(readFileSync(file, 'utf8'));
    assert(exported && typeof exported === 'object', 'the export is JSON');
    log('exported', file);
    await page.locator('#command-plan-state', { hasText: 'on board' }).waitFor();
    // The list: #4 on board, #1 (on board before) replaced, #2 (approved before) replaced.
    const list = page.locator('section[aria-labelledby="s-command-plans"] tbody');
    const stateOf = async (id) => (await list.locator('tr', { has: page.getByRole('link', { name: `#${id}`, exact: true }) }).locator('td').nth(1).textContent()).trim();
    assert((await stateOf(4)) === 'on board', `#4 on board (${await stateOf(4)})`);
    assert((await stateOf(1)) === 'replaced', `#1 replaced (${await stateOf(1)})`);
    // CSV after export re-downloads (GET).
    const [csv] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download CSV again' }).click()]);
    const csvFile = join(artifacts, `exported-${csv.suggestedFilename()}`);
    await csv.saveAs(csvFile);
    assert(readFileSync(csvFile, 'utf8').split('\n').length > 2, 'the CSV has rows');
    const audit = await page.locator('section[aria-labelledby="s-audit-trail"]').textContent();
    assert(/bob/.test(audit) && /alice/.test(audit), `the audit trail names both people (${audit.slice(0, 300)})`);
    await shot(page, 'plan-exported');
    expectClean(problems, [SIGNED_OUT]);
  },

  /** alice (operator) queues a re-plan on the Jobs page; the list follows it to its outcome, a new plan. */
  async jobs(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'alice');
    await ready(page, 'fleet');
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
    const made = /plan #(\d+)/.exec(text);
    assert(/Re-plan/.test(text) && /manual/.test(text) && made, `the run shows its kind, reason and plan (${text})`);
    log('job row:', text.trim().slice(0, 160));
    await shot(page, 'jobs-after-run');
    await page.getByRole('link', { name: `plan #${made[1]}`, exact: true }).click();
    await ready(page, 'plan');
    await page.locator(`section[aria-labelledby="s-plan-${made[1]}"]`).waitFor();
    // Its lifetime table: months at the expected solar activity and the date each re-enters.
    const life = page.locator('table', { has: page.locator('th', { hasText: 'Expected re-entry' }) });
    const lifeText = await life.textContent();
    assert(/expected solar activity/.test(lifeText) && /\d+\.\d months\d+\.\d months\d{4}-\d\d-\d\dT\d\d:\d\dZ/.test(lifeText), `the plan says when each satellite re-enters (${lifeText.slice(0, 300)})`);
    expectClean(problems, [SIGNED_OUT]);
  },

  /** Problems (validation, not found, server down) are shown in words, never a blank page. */
  async errors(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'dana', '/#/feasibility?altitude_km=-3&inclination_deg=51.5');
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
    // An address naming no formation says so, never showing another formation's page.
    await page.goto(`${base}/#/formation?id=424242`);
    await ready(page, 'formation');
    const unknown = await page.locator('main').textContent();
    assert(/No such formation/.test(unknown) && /#424242/.test(unknown), `an unknown formation id is named (${unknown.slice(0, 200)})`);
    assert((await page.locator('#s-status').count()) === 0, 'no formation is shown for an unknown id');
    await page.goto(`${base}/#/plan?formation=abc`);
    await ready(page, 'plan');
    const notId = await page.locator('main').textContent();
    assert(/Not a formation id/.test(notId), `a formation id that is not a number is named (${notId.slice(0, 200)})`);
    // A page that does not exist falls back to the fleet.
    await page.goto(`${base}/#/nowhere`);
    await ready(page, 'fleet');
    expectClean(problems, [
      SIGNED_OUT,
      /feasibility\?altitude_km=-3/,
      /status of 400/,
      /api\/v1\/formations/,
      /ERR_CONNECTION_REFUSED|ERR_FAILED/,
      /status of 500/,
    ]);
  },
  /**
   * An empty fleet offers the forms (no "curl"); a units slip is refused with the server's field
   * shown next to its input; two CubeSats are created and one edited; their (stale) tracking is
   * uploaded; a formation's targets show ΔΩ_f and the analytic minimum time live, compared with
   * the paper (§V-A: Δθ* = 720° at 440 km / 51.5°, ΔΩ_f ≈ −1.486°, ≈ 1116 orbits), the horizon's
   * refusal sits by the horizon input, and the formation is created and then edited.
   */
  async forms(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'alice');
    await ready(page, 'fleet');
    const main = await page.locator('main').textContent();
    assert(!/curl/i.test(main), 'the empty fleet does not send the operator to curl');
    assert(/No satellites yet/.test(main), 'the empty fleet says so');
    await page.locator('#new-satellite[open] form').waitFor();
    await shot(page, 'fleet-empty');
    const form = page.locator('#sat-new-form');
    const fill = async (values) => {
      for (const [label, v] of Object.entries(values)) await form.getByLabel(label, { exact: true }).fill(String(v));
    };
    // A units slip: 750 m² on 1500 kg is 0.5 m²/kg; the hint warns, the server refuses naming the field.
    await fill({ Name: 'CUBE-D', 'NORAD catalog number (optional)': 90004, 'Mass [kg]': 1500, 'Drag coefficient C_d': 2.2, 'High-drag area [m²]': 750, 'Low-drag area [m²]': 150 });
    const live = await page.locator('#sat-new-area-high-live').textContent();
    assert(/0\.500 m²\/kg/.test(live) && /refuse/.test(live), `the area/mass hint warns (${live})`);
    await form.getByRole('button', { name: 'Create satellite' }).click();
    const fieldErr = form.locator('#sat-new-area-high').locator('xpath=..').locator('.field-error');
    await fieldErr.waitFor();
    assert((await form.locator('#sat-new-area-high').getAttribute('aria-invalid')) === 'true', 'the area input is marked invalid');
    log('units slip refused next to the area input:', (await fieldErr.textContent()).slice(0, 120));
    await shot(page, 'satellite-field-error');
    // The paper's CubeSat (1.5 kg, C_d 2.2, 0.075 / 0.015 m²): LOW_DRAG flies u = 0.2.
    await fill({ 'Mass [kg]': 1.5, 'High-drag area [m²]': 0.075, 'Low-drag area [m²]': 0.015 });
    assert(/u = area_low\/area_high = 0\.200/.test(await page.locator('#sat-new-area-low-live').textContent()), 'the low-drag ratio is shown');
    await form.getByRole('button', { name: 'Create satellite' }).click();
    await page.locator('.flash', { hasText: 'Satellite CUBE-D (#1) created' }).waitFor();
    assert((await form.locator('.field-error').count()) === 0, 'the field error is gone once saved');
    await fill({ Name: 'CUBE-X', 'NORAD catalog number (optional)': 90005, 'Mass [kg]': 1.5, 'Drag coefficient C_d': 2.2, 'High-drag area [m²]': 0.075, 'Low-drag area [m²]': 0.015 });
    await form.getByRole('button', { name: 'Create satellite' }).click();
    await page.locator('.flash', { hasText: 'Satellite CUBE-X (#2) created' }).waitFor();
    assert((await page.locator('.flash', { hasText: 'CUBE-D (#1) created' }).count()) === 0, 'the earlier success message is cleared');
    // Edit: CUBE-X becomes CUBE-E.
    await page.getByRole('button', { name: 'Edit CUBE-X' }).click();
    const edit = page.locator('#sat-2-form');
    await edit.getByLabel('Name', { exact: true }).fill('CUBE-E');
    await edit.getByRole('button', { name: 'Save CUBE-X' }).click();
    await edit.locator('.flash', { hasText: 'Satellite CUBE-E (#2) saved' }).waitFor();
    await page.locator('section[aria-labelledby="s-satellites"] tbody tr', { hasText: 'CUBE-E' }).waitFor();
    log('CUBE-D created, CUBE-X renamed CUBE-E');
    // Their tracking, five days old, through the upload form.
    await page.getByRole('link', { name: 'Tracking upload', exact: true }).click();
    await ready(page, 'tracking');
    await page.getByLabel('Or choose a file').setInputFiles(process.env.DRAGFLEET_STALE_TLE);
    await page.locator('#tracking-report', { hasText: 'Loaded stale-cubes.tle' }).waitFor();
    await page.getByRole('button', { name: 'Upload' }).click();
    await page.locator('#tracking-summary', { hasText: '16 accepted' }).waitFor();
    // The formation form, with the feasibility of each target as the operator types.
    await page.getByRole('link', { name: 'Fleet', exact: true }).click();
    await ready(page, 'fleet');
    const ff = page.locator('#ff-new-form');
    await page.locator('#new-formation[open]').waitFor();
    await ff.getByLabel('Formation name').fill('pair-de');
    await ff.getByLabel('Chief').selectOption({ label: 'CUBE-D (#1)' });
    await ff.getByLabel('Member 1', { exact: true }).selectOption({ label: 'CUBE-E (#2)' });
    // The preview orbit comes from the chief's tracking (about 440 km); the paper's orbit exactly:
    await page.waitForFunction(() => document.querySelector('#ff-new-preview-altitude').value !== '');
    const tracked = Number(await ff.locator('#ff-new-preview-altitude').inputValue());
    assert(Math.abs(tracked - 440) < 15, `the preview starts at the chief's tracked altitude (${tracked} km)`);
    await ff.getByLabel('Preview altitude [km]').fill('440');
    await ff.getByLabel('Preview inclination [deg]').fill('51.5');
    await ff.getByLabel('Δθ_f [deg]').fill('0');
    await ff.getByLabel('ℓ (whole relative revolutions)').fill('2');
    const out = ff.locator('#ff-new-m0-feasibility');
    const settled = async (l) => {
      await page.waitForFunction(
        ([sel, want]) => {
          const el = document.querySelector(sel);
          return el && el.dataset.draanFDeg && Math.abs(Number(el.dataset.draanFDeg) - want) < 0.05;
        },
        ['#ff-new-m0-feasibility', -0.743 * l]
      );
      return { draan: Number(await out.getAttribute('data-draan-f-deg')), orbits: Number(await out.getAttribute('data-min-orbits')), text: await out.textContent() };
    };
    const two = await settled(2);
    // The paper: ΔΩ_f = 2 k4·360° ≈ −1.486°; analytic minimum ≈ 1116 orbits (design.md).
    assert(Math.abs(two.draan + 1.486) < 0.01, `ℓ = 2: ΔΩ_f ≈ −1.486° (${two.draan})`);
    assert(Math.abs(two.orbits - 1116) / 1116 < 0.02, `ℓ = 2: about 1116 orbits (${two.orbits})`);
    assert(/ΔΩ_f = -1\.48\d\d deg/.test(two.text) && /orbits = \d+\.\d days/.test(two.text), `shown with units (${two.text})`);
    log('ℓ = 2:', two.text);
    // Typing ℓ = 1 updates it: one revolution of k4 (−0.743°, first-order J2: −3.5 J2 (R/a)² cos i · 360°).
    await ff.getByLabel('ℓ (whole relative revolutions)').fill('1');
    const one = await settled(1);
    const J2 = 1.08262668e-3;
    const k4 = -3.5 * J2 * (6378.137 / (6378.137 + 440)) ** 2 * Math.cos((51.5 * Math.PI) / 180);
    assert(Math.abs(one.draan - k4 * 360) < 0.01, `ℓ = 1: ΔΩ_f = k4·360° = ${(k4 * 360).toFixed(4)}° (${one.draan})`);
    assert(one.orbits < two.orbits, `one revolution takes less time (${one.orbits} < ${two.orbits})`);
    // The live plan from this five-day-old tracking is refused, saying how old it is.
    const livePlan = ff.locator('#ff-new-plan-preview[data-state="refused"]', { hasText: 'older than the' });
    await livePlan.waitFor();
    const refusal = await livePlan.textContent();
    assert(/older than the/.test(refusal), `the live plan refuses stale tracking and says so (${refusal.slice(0, 200)})`);
    log('live plan:', refusal.slice(0, 160));
    // Too short a horizon: the hint says so, and the server's refusal sits by the horizon input.
    await ff.getByLabel('Horizon [orbits]').fill('100');
    await ff.locator('#ff-new-m0-feasibility', { hasText: 'the horizon must be at least' }).waitFor();
    await shot(page, 'formation-form');
    await ff.getByRole('button', { name: 'Create formation' }).click();
    const horizonErr = ff.locator('#ff-new-horizon').locator('xpath=..').locator('.field-error');
    await horizonErr.waitFor();
    log('horizon refused next to its input:', (await horizonErr.textContent()).slice(0, 120));
    await ff.getByLabel('Horizon [orbits]').fill('1500');
    await ff.getByRole('button', { name: 'Create formation' }).click();
    await ready(page, 'formation');
    await page.locator('main h1', { hasText: 'Formation' }).waitFor();
    await page.waitForFunction(() => /pair-de/.test(document.querySelector('#formation-formation')?.selectedOptions[0]?.textContent || ''));
    const members = await page.locator('section[aria-labelledby="s-members-now"]').textContent();
    assert(/ℓ = 1/.test(members), `the target is ℓ = 1 (${members.slice(0, 200)})`);
    // Edit: ℓ = 2.
    await page.locator('#edit-formation > summary').click();
    const ef = page.locator('#ff-1-form');
    await ef.getByLabel('ℓ (whole relative revolutions)').fill('2');
    await ef.getByRole('button', { name: 'Save pair-de' }).click();
    await page.waitForFunction(() => /ℓ = 2/.test(document.querySelector('section[aria-labelledby="s-members-now"]')?.textContent || ''));
    log('formation pair-de created with ℓ = 1 and edited to ℓ = 2');
    await shot(page, 'formation-edited');
    // The live plan's refusals of this stale tracking are answers the page shows, not faults.
    expectClean(problems, [SIGNED_OUT, /status of 4\d\d/, /api\/v1\/(satellites|formations)$/, /api\/v1\/feasibility/, /plan-preview$/]);
  },

  /**
   * alice (operator) edits the seeded formation's second target from ℓ = 2 to ℓ = 1: the editor
   * re-plans the whole formation as she types (nothing is saved), and the maneuver time shown
   * drops from beyond the ℓ = 2 analytic minimum to below it.
   */
  async livePlan(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'alice', '/#/formation');
    await ready(page, 'formation');
    await page.locator('#edit-formation > summary').click();
    const ef = page.locator('#ff-1-form');
    const solvedOrbits = async (previous) => {
      await page.waitForFunction(
        (prev) => {
          const el = document.querySelector('#ff-1-plan-preview');
          return el && el.dataset.state === 'solved' && el.dataset.maneuverOrbits && el.dataset.maneuverOrbits !== prev;
        },
        previous
      );
      const el = ef.locator('#ff-1-plan-preview');
      return { orbits: Number(await el.getAttribute('data-maneuver-orbits')), text: await el.textContent() };
    };
    const before = await solvedOrbits(null);
    // design.md: ℓ = 2 at 440 km / 51.5° with ±10 km needs at least ≈ 1116 orbits (bang-bang bound).
    assert(before.orbits >= 1116 * 0.98, `with ℓ = 2 the maneuver takes at least the analytic minimum (${before.orbits} orbits)`);
    assert(/Solved in \d/.test(before.text) && /not saved/.test(before.text), `the preview says how it was made (${before.text})`);
    assert(/months to re-entry after it in LOW drag at the expected solar activity \(\d{4}-\d\d-\d\dT\d\d:\d\dZ, \d+\.\d months after the maneuver\)/.test(before.text), `the preview says when the first satellite re-enters (${before.text})`);
    log('live plan, ℓ = 1, 2:', before.text.slice(0, 160));
    // The second member a quarter revolution past the first (the same slot would be a collision,
    // which the planner refuses): Δθ* = 450° needs less than the 720° minimum.
    await ef.getByLabel('Δθ_f [deg]').nth(1).fill('90');
    await ef.getByLabel('ℓ (whole relative revolutions)').nth(1).fill('1');
    const after = await solvedOrbits(String(before.orbits));
    assert(after.orbits < 1116, `with Δθ* = 360°, 450° it ends before the ℓ = 2 minimum (${after.orbits} orbits)`);
    log('live plan, Δθ* = 360°, 450°:', after.text.slice(0, 160));
    await shot(page, 'formation-live-plan');
    // Nothing was saved: the page still shows the stored targets.
    const members = await page.locator('section[aria-labelledby="s-members-now"]').textContent();
    assert(/ℓ = 2/.test(members), `the stored target is still ℓ = 2 (${members.slice(0, 200)})`);
    expectClean(problems, [SIGNED_OUT]);
  },

  /**
   * alice crosses the seeded formation's targets in the editor (the member 1 km below the chief
   * given ℓ = 2, the one 2 km below ℓ = 1) and asks for slots: the server gives the farther slot
   * back to the lower, faster-drifting member (it gets there soonest), says how much sooner, and
   * Apply puts the targets back in the rows; nothing is saved.
   */
  async slots(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'alice', '/#/formation');
    await ready(page, 'formation');
    await page.locator('#edit-formation > summary').click();
    const ef = page.locator('#ff-1-form');
    const l = ef.getByLabel('ℓ (whole relative revolutions)');
    await l.nth(0).fill('2');
    await l.nth(1).fill('1');
    await ef.getByRole('button', { name: 'Choose slots' }).click();
    const out = ef.locator('#ff-1-slot-allocation[data-state="chosen"]');
    await out.waitFor({ timeout: 120000 });
    const text = await out.textContent();
    assert(/Allocated: settles at orbit \d+/.test(text) && /sooner than the given order/.test(text), `the allocation says what it gains (${text.slice(0, 200)})`);
    assert(/slot 2: Δθ_f 0\.000 ?°, ℓ 1/.test(text) && /slot 1: Δθ_f 0\.000 ?°, ℓ 2/.test(text), `the members swap slots (${text.slice(0, 400)})`);
    log('slot allocation:', text.slice(0, 200));
    await shot(page, 'formation-slot-allocation');
    await ef.getByRole('button', { name: 'Apply to the members' }).click();
    assert((await l.nth(0).inputValue()) === '1' && (await l.nth(1).inputValue()) === '2', 'Apply puts ℓ = 1, 2 back in the rows');
    await ef.locator('#ff-1-slot-allocation', { hasText: 'save the formation to keep them' }).waitFor();
    const members = await page.locator('section[aria-labelledby="s-members-now"]').textContent();
    assert(/ℓ = 2/.test(members), `nothing was saved (${members.slice(0, 200)})`);
    // The live plan and the allocation share the one planner: whichever comes second is told
    // 503 (busy) and asks again.
    expectClean(problems, [SIGNED_OUT, /\b503\b.*\/(plan-preview|slot-allocation)$/]);
  },

  /**
   * Five-day-old tracking: the formation page warns and its drift badge is "unknown", never green;
   * the planner is refused naming the satellites and their age, the checkbox appears, and with it
   * ticked the plan is made and marked as made from stale tracking.
   */
  async stale(browser) {
    const { page, problems } = await newPage(browser);
    const post = async (path, data, contentType = 'application/json') => {
      const r = await page.request.post(`${base}${path}`, { headers: { Authorization: SEEDER_AUTH, 'Content-Type': contentType }, data });
      assert(r.ok(), `POST ${path}: ${r.status()} ${await r.text()}`);
      return r.json();
    };
    const ids = [];
    for (const [name, norad] of [['CUBE-D', 90004], ['CUBE-E', 90005]]) {
      ids.push((await post('/api/v1/satellites', { name, norad_id: norad, mass_kg: 1.5, drag_coefficient: 2.2, area_high_m2: 0.075, area_low_m2: 0.015 })).id);
    }
    const report = await post('/api/v1/tracking', readFileSync(process.env.DRAGFLEET_STALE_TLE, 'utf8'), 'text/plain');
    assert(report.accepted === 16, `16 element sets accepted (${report.accepted})`);
    await post('/api/v1/formations', { name: 'pair-de', chief_id: ids[0], members: [{ satellite_id: ids[1], dtheta_f_deg: 0, l: 1 }], da_min_km: -10, da_max_km: 10, horizon_orbits: 1500 });
    await signIn(page, 'alice', '/#/formation');
    await ready(page, 'formation');
    const status = page.locator('section[aria-labelledby="s-status"]');
    const flag = await page.locator('#drift-flag').textContent();
    assert(/drift unknown/.test(flag) && /stale/.test(flag), `the drift badge says unknown (${flag})`);
    assert((await status.locator('.badge-ok').count()) === 0, 'no green badge in the status beside stale tracking');
    assert((await status.locator('.badge-warn', { hasText: 'stale' }).count()) >= 1, 'staleness is a warning');
    await shot(page, 'formation-stale');
    await page.getByRole('link', { name: 'Plan', exact: true }).click();
    await ready(page, 'plan');
    assert(await page.locator('section[aria-labelledby="s-plans"] .stale-accept').isHidden(), 'no checkbox before the server refuses');
    await page.getByLabel('the start of the next command window', { exact: false }).check();
    await page.getByRole('button', { name: 'Run the planner' }).click();
    const warning = page.locator('section[aria-labelledby="s-plans"] .flag-warn');
    await warning.waitFor();
    const text = await warning.textContent();
    assert(/CUBE-D/.test(text) && /\d+ d/.test(text) && /72 h/.test(text), `the refusal names the satellite, its age and the limit (${text})`);
    assert((await page.locator('section[aria-labelledby="s-plans"] .error').count()) === 0, 'stale tracking is a warning, not an error');
    const accept = page.getByLabel('Accept stale tracking', { exact: false }).first();
    await accept.waitFor();
    await shot(page, 'plan-stale-refused');
    await accept.check();
    await page.getByRole('button', { name: 'Run the planner' }).click();
    await page.locator('.flash', { hasText: /Plan #1 stored/ }).waitFor({ timeout: 120000 });
    const row = await page.locator('section[aria-labelledby="s-plans"] tbody tr').first().textContent();
    assert(/stale tracking accepted/.test(row) && /next command window/.test(row), `the plan records the accepted staleness and its start (${row})`);
    assert((await page.locator('section[aria-labelledby="s-plans"] .flag-warn').count()) === 0, 'the warning is gone once planned');
    log('plan #1 from stale tracking, accepted:', row.trim().slice(0, 160));
    await shot(page, 'plan-stale-accepted');
    expectClean(problems, [SIGNED_OUT, /status of 422/, /formations\/1\/plans/]);
  },

  /**
   * The week view: each satellite's attitude now and next switch (ISO UTC with Z and "in …"),
   * command plan #1 on board and #2 approved, waiting; the next switch is the first command after
   * now in command plan #1 itself.
   */
  async week(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'dana', '/#/week');
    await ready(page, 'week');
    await noErrorBoxes(page);
    const cp1 = await (await page.request.get(`${base}/api/v1/command-plans/1`, { headers: { Authorization: SEEDER_AUTH } })).json();
    assert(cp1.state === 'on_board', `command plan #1 is on board (${cp1.state})`);
    const rows = page.locator('section[aria-labelledby="s-attitude-now-and-the-next-switch"] tbody tr');
    assert((await rows.count()) === 4, 'one row per satellite');
    let switches = 0;
    for (const sat of cp1.satellites) {
      const row = rows.filter({ hasText: sat.name });
      const text = await row.textContent();
      assert(/#1\s*on board/.test(text), `${sat.name}: #1 on board (${text})`);
      assert(/#2\s*approved, waiting for uplink/.test(text), `${sat.name}: #2 approved, waiting (${text})`);
      assert(/HIGH drag|LOW drag/.test(await row.locator('.attitude-now').textContent()), `${sat.name}: attitude now`);
      const nowS0 = Date.now() / 1000;
      const later = sat.commands.filter((c) => Date.parse(c.time) / 1000 > nowS0 + 60);
      if (!(await row.locator('.next-switch').count())) {
        assert(!later.length, `${sat.name}: no next switch shown, and command plan #1 has none after now`);
        log(`${sat.name}: no switch commanded after now`);
        continue;
      }
      switches += 1;
      const next = row.locator('.next-switch');
      const shown = await next.locator('time').textContent();
      assert(/^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$/.test(shown), `${sat.name}: next switch in ISO UTC with Z (${shown})`);
      const nowS = Date.now() / 1000;
      const times = sat.commands.map((c) => Date.parse(c.time) / 1000);
      const t = Date.parse(shown) / 1000;
      // The page shows instants to the nearest second; commands carry fractions of one.
      const m = times.find((x) => Math.abs(x - t) <= 0.5);
      assert(m !== undefined, `${sat.name}: the next switch is one of command plan #1's commands (${shown})`);
      assert(times.filter((x) => x < m).every((x) => x <= nowS), `${sat.name}: no command between now and the next switch`);
      const rel = /\(in (?:(\d+) d )?(?:(\d+) h ?)?(?:(\d+) min)?(?:(\d+) s)?\)/.exec(await next.textContent());
      assert(rel, `${sat.name}: relative time shown (${await next.textContent()})`);
      const relS = (Number(rel[1] || 0) * 86400) + (Number(rel[2] || 0) * 3600) + (Number(rel[3] || 0) * 60) + Number(rel[4] || 0);
      assert(Math.abs(relS - (t - nowS)) < 3600 + 120, `${sat.name}: "in …" matches the switch time (${relS} s vs ${t - nowS} s)`);
      log(`${sat.name}: next switch ${(await next.textContent()).trim()}`);
    }
    assert(switches >= 1, 'at least one satellite has a next switch');
    const iss = await rows.filter({ hasText: 'ISS (ZARYA)' }).textContent();
    assert(/not in a formation/.test(iss), `the ISS flies no formation (${iss})`);
    assert((await page.locator('main .timeline canvas').count()) >= 3, 'a timeline per commanded satellite');
    await shot(page, 'week');
    expectClean(problems, [SIGNED_OUT]);
  },

  /**
   * Charts: date labels never overlap and stay inside the canvas at any zoom, the y labels are
   * whole ("Spherical distance [km]") and fit, the hover legend shows a measurement only where one
   * was taken, and the words and numbers read right ("1 command", never "-0.0").
   */
  async charts(browser) {
    const { page, problems } = await newPage(browser);
    await signIn(page, 'dana', '/#/formation');
    await ready(page, 'formation');
    const check = async (label) => {
      const all = await page.evaluate(() => [...document.querySelectorAll('main figure.chart')].map((f) => ({ title: f.getAttribute('aria-label'), g: f.dfChart.geometry() })));
      for (const { title, g } of all) {
        if (!g.xTime) continue;
        const t = g.xTicks;
        assert(t.length >= 2, `${label} ${title}: at least two date labels (${t.length})`);
        for (let i = 0; i + 1 < t.length; i++) {
          const gap = t[i + 1].x - t[i + 1].width / 2 - (t[i].x + t[i].width / 2);
          assert(gap >= 4, `${label} ${title}: "${t[i].text}" and "${t[i + 1].text}" overlap (gap ${gap.toFixed(1)} px)`);
        }
        const last = t[t.length - 1];
        assert(last.x + last.width / 2 <= g.canvasWidth && t[0].x - t[0].width / 2 >= 0, `${label} ${title}: the last label "${last.text}" is not clipped (${(last.x + last.width / 2).toFixed(1)} of ${g.canvasWidth} px)`);
        for (const x of t) assert(/^(\d{4}-\d\d(-\d\d)?|\d\d:\d\d(:\d\d)?(\n\d{4}-\d\d-\d\d)?)$/.test(x.text), `${label} ${title}: ISO label "${x.text}"`);
        assert(g.yAxisSize >= g.yWidestTick + 24, `${label} ${title}: y axis wide enough (${g.yAxisSize} px for ${g.yWidestTick.toFixed(0)} px labels)`);
        assert(g.yLabelWidth <= g.plotHeight, `${label} ${title}: the y label "${g.yLabel}" fits the plot height`);
      }
      return all;
    };
    const at = await check('full range');
    // The crossings marked on the Δθ chart are the planner's: where a pair's closest approach is
    // at a crossing (`separations[].crossing`, the server's ψ = Δθ + ΔΩ cos i along the LP's
    // exact zero-order hold), the chart lists that pair passing within an orbit of it (the chart
    // interpolates ψ linearly between the plan's nodes, one orbit apart).
    const plans = await (await page.request.get(`${base}/api/v1/formations/1/plans?limit=1`, { headers: { Authorization: SEEDER_AUTH } })).json();
    const latest = await (await page.request.get(`${base}/api/v1/plans/${plans[0].id}`, { headers: { Authorization: SEEDER_AUTH } })).json();
    const sats = await (await page.request.get(`${base}/api/v1/satellites`, { headers: { Authorization: SEEDER_AUTH } })).json();
    const nameOf = new Map((sats.items || sats).map((x) => [x.id, x.name]));
    const listed = (await page.locator('#formation-crossings').count()) ? await page.locator('#formation-crossings').textContent() : '';
    const marked = [...listed.matchAll(/(\S+) × (\S+) (\d{4}-\d\d-\d\dT\d\d:\d\dZ)/g)].map((m) => ({ pair: [m[1], m[2]].sort().join(' × '), t: Date.parse(m[3]) / 1000 }));
    const atCrossing = latest.result.separations.filter((x) => x.crossing);
    // The ℓ = 2 member must pass the chief's place once (ψ from its start to 720° (1 + k4 cos i)
    // ≈ 719°), nearer there than anywhere else on the way (elsewhere degrees apart along the track).
    assert(atCrossing.length >= 1, `the plan reports a closest approach at a crossing (${JSON.stringify(latest.result.separations)})`);
    for (const x of atCrossing) {
      const pair = [nameOf.get(x.satellite_id), nameOf.get(x.other_satellite_id)].sort().join(' × ');
      const t = Date.parse(x.at) / 1000;
      const near = marked.filter((m) => m.pair === pair && Math.abs(m.t - t) <= latest.result.period_s);
      assert(near.length === 1, `the planner's crossing ${pair} at ${x.at} is marked once within an orbit (${listed})`);
    }
    log(`crossings marked: ${marked.length} (${listed.slice(0, 200)}); the planner's closest approaches at a crossing: ${atCrossing.length}`);
    const labels = at.map((c) => c.g.yLabel);
    assert(labels.includes('Spherical distance [km]'), `the y label is whole (${labels.join(', ')})`);
    // Zoom in six times (to hours) and out again: readable at every step.
    for (let k = 1; k <= 6; k++) {
      await page.getByRole('button', { name: /^Zoom in: Δθ/ }).click();
      const g = await check(`zoom in ×${2 ** k}`);
      log(`zoom ×${2 ** k}: ${g[0].g.xTicks.map((x) => x.text.replace('\n', ' ')).join(' | ')}`);
    }
    await page.getByRole('button', { name: /^Reset zoom: Δθ/ }).click();
    await page.getByRole('button', { name: /^Zoom out: Δθ/ }).click();
    await check('zoom out');
    await page.getByRole('button', { name: /^Reset zoom: Δθ/ }).click();
    // Hover: on a measurement the legend shows it; half a day from any, "—" (not the last one carried).
    const fig = page.locator('main figure.chart').first();
    await fig.scrollIntoViewIfNeeded();
    const measuredXs = () => {
      const u = document.querySelector('main figure.chart').dfChart.u;
      const si = u.series.findIndex((s) => / measured$/.test(s.label || ''));
      return { si, xs: u.data[0].filter((_, i) => u.data[si][i] !== undefined && u.data[si][i] !== null) };
    };
    // The week of daily measurements across the plot: half a day is tens of pixels.
    await page.evaluate(`(${measuredXs})()`).then((m) =>
      page.evaluate(([a, b]) => document.querySelector('main figure.chart').dfChart.u.setScale('x', { min: a, max: b }), [m.xs[0] - 43200, m.xs[m.xs.length - 1] + 43200])
    );
    await page.waitForTimeout(100);
    const probe = await page.evaluate(() => {
      const f = document.querySelector('main figure.chart');
      const u = f.dfChart.u;
      const si = u.series.findIndex((s) => / measured$/.test(s.label || ''));
      const xs = u.data[0].filter((_, i) => u.data[si][i] !== undefined && u.data[si][i] !== null);
      const over = f.querySelector('.u-over').getBoundingClientRect();
      const px = (x) => over.left + u.valToPos(x, 'x');
      return { si, label: u.series[si].label, on: px(xs[3]), off: px((xs[3] + xs[4]) / 2), y: over.top + over.height / 2, value: u.data[si][u.data[0].indexOf(xs[3])] };
    });
    const legendValue = async () => (await fig.locator('.u-legend .u-series').nth(probe.si).locator('.u-value').textContent()).trim();
    await page.mouse.move(probe.on - 20, probe.y);
    await page.mouse.move(probe.on, probe.y, { steps: 2 });
    const onText = await legendValue();
    assert(onText === `${probe.value.toFixed(3)} deg`, `on a measurement the legend shows it (${onText} vs ${probe.value.toFixed(3)} deg)`);
    await page.mouse.move(probe.off, probe.y, { steps: 3 });
    const offText = await legendValue();
    assert(offText === '—', `half a day from any measurement the legend shows none (${offText})`);
    log(`hover ${probe.label}: on a measurement "${onText}", between two "${offText}"`);
    await page.screenshot({ path: join(artifacts, 'formation-charts-viewport.png') });
    // Words and numbers.
    const fmt = await page.evaluate(async () => {
      const f = await import('/ui/js/format.js');
      return { one: f.plural(1, 'command'), two: f.plural(2, 'command'), zero: f.num(-0.04, 1, 'min'), signedZero: f.signed(-0.004, 2, 'deg'), t: f.utc('2026-12-07T12:10:00.4Z') };
    });
    assert(fmt.one === '1 command' && fmt.two === '2 commands', `pluralisation (${fmt.one}, ${fmt.two})`);
    assert(fmt.zero === '0.0 min' && fmt.signedZero === '0.00 deg', `no "-0.0" (${fmt.zero}, ${fmt.signedZero})`);
    assert(fmt.t === '2026-12-07T12:10:00Z', `ISO UTC with Z (${fmt.t})`);
    await page.goto(`${base}/#/plan`);
    await ready(page, 'plan');
    const planText = await page.locator('main').textContent();
    assert(!/\b1 commands\b/.test(planText) && !/-0\.0+\b(?!\d)/.test(planText), 'no "1 commands" or "-0.0" on the plan page');
    await check('plan page');
    await shot(page, 'plan-charts');
    expectClean(problems, [SIGNED_OUT]);
  },
};

/**
 * ada (admin) manages accounts: the Accounts page is in her navigation; she creates erin with a
 * password, makes her an approver, disables and enables her; she creates a token for a new
 * service account, its secret shown once, which works until she revokes it.
 */
scenarios.accounts = async (browser) => {
  const { page, problems } = await newPage(browser);
  await signIn(page, 'ada');
  await ready(page, 'fleet');
  await page.getByRole('navigation', { name: 'Pages' }).getByRole('link', { name: 'Accounts', exact: true }).click();
  await ready(page, 'accounts');
  await noErrorBoxes(page);
  await checkLabels(page);
  const accounts = page.locator('section[aria-labelledby="s-accounts"] tbody');
  for (const name of ['alice', 'bob', 'dana', 'ada']) await accounts.locator('tr', { hasText: name }).first().waitFor();
  const alice = await accounts.locator('tr', { hasText: 'alice' }).textContent();
  assert(/password/.test(alice) && /active/.test(alice), `alice signs in with a password and is active (${alice})`);
  // A new person.
  await page.getByLabel('Account name').fill('erin');
  await page.getByLabel('Role', { exact: true }).selectOption('operator');
  await page.getByLabel('Password (people; leave empty for a service account)').fill('erin has a long password');
  await page.getByRole('button', { name: 'Create account' }).click();
  await page.locator('#account-status .flash', { hasText: 'Account erin (operator, signs in with its password) created' }).waitFor();
  const erin = accounts.locator('tr', { hasText: 'erin' });
  await page.getByLabel('Role of erin').selectOption('approver');
  await page.locator('#account-status .flash', { hasText: 'erin is now approver' }).waitFor();
  await page.getByRole('button', { name: 'Disable erin' }).click();
  await erin.locator('.badge-bad', { hasText: 'disabled' }).waitFor();
  await page.getByRole('button', { name: 'Enable erin' }).click();
  await erin.locator('.badge-ok', { hasText: 'active' }).waitFor();
  log('erin created, made approver, disabled and enabled');
  // A token for a new service account: the secret once, then it works until revoked.
  await page.getByLabel('Account', { exact: true }).fill('ci-bot');
  await page.getByLabel('Role of a new service account').selectOption('operator');
  await page.getByLabel('What the token is for').fill('nightly export');
  await page.getByRole('button', { name: 'Create token' }).click();
  const secretInput = page.getByLabel('Secret', { exact: true });
  await secretInput.waitFor();
  const secret = await secretInput.inputValue();
  assert(secret.length >= 20 && (await secretInput.getAttribute('readonly')) !== null, 'the secret is shown in a read-only field');
  assert(/shown only this once/.test(await page.locator('#token-secret-box').textContent()), 'a warning says the secret is shown once');
  await shot(page, 'accounts');
  const whoami = async () => page.request.get(`${base}/api/v1/session`, { headers: { Authorization: `Bearer ${secret}` } });
  const ok = await whoami();
  const bot = await ok.json();
  assert(ok.status() === 200 && bot.name === 'ci-bot' && bot.role === 'operator' && bot.via === 'token', `the token acts as ci-bot (${JSON.stringify(bot)})`);
  assert(/tokens only/.test(await accounts.locator('tr', { hasText: 'ci-bot' }).textContent()), 'ci-bot is a service account');
  const tokens = page.locator('section[aria-labelledby="s-tokens"] tbody');
  const row = tokens.locator('tr', { hasText: 'nightly export' });
  await row.getByRole('button', { name: /^Revoke token #\d+$/ }).click();
  await row.locator('.badge-bad', { hasText: 'revoked by ada' }).waitFor();
  assert(/nightly export/.test(await tokens.locator('tr').first().textContent()), 'the newest token is listed first');
  assert((await whoami()).status() === 401, 'a revoked token no longer works');
  log('token for ci-bot created, used and revoked');
  expectClean(problems, [SIGNED_OUT]);
  // erin changes her own password from the header's link: the current one is asked again, and
  // her sessions end, so she signs in again with the new one.
  const { page: ep, problems: eProblems } = await newPage(browser);
  await signIn(ep, 'erin', '/', 'erin has a long password');
  await ep.locator('#session').getByRole('link', { name: 'Password' }).click();
  await ready(ep, 'password');
  await checkLabels(ep);
  await shot(ep, 'password');
  await ep.getByLabel('Current password').fill('not erin’s password');
  await ep.getByLabel('New password', { exact: true }).fill('erin has a newer password');
  await ep.getByLabel('New password again').fill('erin has a newer password');
  await ep.getByRole('button', { name: 'Change password' }).click();
  await ep.locator('#password-current[aria-invalid="true"]').waitFor();
  await ep.getByLabel('Current password').fill('erin has a long password');
  await ep.getByRole('button', { name: 'Change password' }).click();
  await ep.locator('#password-changed').waitFor();
  await ep.getByRole('button', { name: 'Sign in again' }).click();
  await signIn(ep, 'erin', null, 'erin has a newer password');
  log('erin changed her password and signed in with the new one');
  expectClean(eProblems, [SIGNED_OUT, /\b400\b.*\/api\/v1\/session\/password$/]);
};

/**
 * The alarm banner (browser.rs seeds CUBE-D's tracking five days old, past the 72 h limit, and
 * CUBE-E's 60 h old, past the limit less a day): on every page, critical first and announced, red
 * while a critical alarm is unacknowledged; alice (operator) acknowledges CUBE-D's with a comment,
 * the banner collapses it to "1 acknowledged" and turns amber, the audit log has it as hers; dana
 * (viewer) sees the banner but may not acknowledge.
 */
scenarios.alarms = async (browser) => {
  const { page, problems } = await newPage(browser);
  await signIn(page, 'alice', '/#/fleet');
  await ready(page, 'fleet');
  const banner = page.locator('#alarms');
  const head = banner.locator('.alarms-head');
  const open = banner.locator('ul[aria-label="Unacknowledged alarms"] > li');
  await head.filter({ hasText: '2 active alarms: 1 critical, 1 warning' }).waitFor();
  const texts = await open.allTextContents();
  assert(texts.length === 2 && /^critical/.test(texts[0]) && /CUBE-D/.test(texts[0]) && /^warning/.test(texts[1]) && /CUBE-E/.test(texts[1]), `critical first: ${texts.join(' | ')}`);
  // The figures of the rule file: 123 h old against the 72 h limit; 60 h old, refused in 12 h.
  assert(/123\.\d h old, past the 72 h limit/.test(texts[0]), `CUBE-D's age and the limit: ${texts[0]}`);
  assert(/60\.\d h old/.test(texts[1]) && /past 72 h, in 1[12]\.\d h/.test(texts[1]), `CUBE-E's age and time left: ${texts[1]}`);
  assert((await banner.locator('li.alarm-critical[role="alert"]').count()) === 1, 'the new critical alarm is announced (role alert)');
  assert((await banner.locator('li.alarm-warning[role="alert"]').count()) === 0, 'a warning is not an alert');
  const colour = async () => page.evaluate(() => getComputedStyle(document.getElementById('alarms')).borderLeftColor);
  assert((await colour()) === 'rgb(179, 38, 30)', `red while a critical alarm is unacknowledged (${await colour()})`);
  await checkLabels(page);
  await shot(page, 'alarms-fleet');
  // Every page shows it: the week view and the jobs page.
  for (const [link, name] of [['Week view', 'week'], ['Jobs', 'jobs']]) {
    await page.getByRole('navigation', { name: 'Pages' }).getByRole('link', { name: link, exact: true }).click();
    await ready(page, name);
    await head.filter({ hasText: '2 active alarms' }).waitFor();
    assert((await open.count()) === 2, `${name}: both alarms in the banner`);
  }
  // The subject links to its satellite on the fleet page, marked there.
  await banner.getByRole('link', { name: 'CUBE-E', exact: true }).click();
  await ready(page, 'fleet');
  const marked = await page.locator('main tr.row-selected').allTextContents();
  assert(marked.length === 1 && marked[0].includes('CUBE-E'), `the alarm's satellite is marked: ${marked.join(' | ')}`);
  log('banner on the fleet, week and jobs pages; its link marks the satellite');

  // alice acknowledges CUBE-D's alarm with a comment.
  await banner.getByRole('button', { name: /^Acknowledge CUBE-D/ }).click();
  const comment = page.getByLabel('Comment (optional)');
  await comment.waitFor();
  assert(await comment.evaluate((el) => el === document.activeElement), 'the comment field has the focus');
  await checkLabels(page);
  await comment.fill('provider feed restarted, ticket 4711');
  await shot(page, 'alarms-acknowledging');
  await page.getByRole('button', { name: 'Confirm acknowledgement', exact: true }).click();
  await head.filter({ hasText: '1 active alarm: 1 warning' }).waitFor();
  assert((await colour()) === 'rgb(208, 138, 0)', `amber with only a warning left (${await colour()})`);
  const summary = banner.locator('details.alarms-acknowledged > summary');
  assert((await summary.textContent()).trim() === '1 acknowledged', 'the acknowledged alarm is collapsed to a count');
  await summary.click();
  const acked = banner.locator('li.alarm-acknowledged', { hasText: 'CUBE-D' });
  await acked.waitFor();
  const ackedText = await acked.textContent();
  assert(/Acknowledged by alice at \d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ: “provider feed restarted, ticket 4711”/.test(ackedText), `who, when and why: ${ackedText}`);
  await shot(page, 'alarms-acknowledged');
  // Still acknowledged, and open, after a page change (the banner is polled again).
  await page.getByRole('navigation', { name: 'Pages' }).getByRole('link', { name: 'Formation', exact: true }).click();
  await ready(page, 'formation');
  await head.filter({ hasText: '1 active alarm: 1 warning' }).waitFor();
  assert(await acked.isVisible(), 'the acknowledged alarms stay open across pages');
  // The audit log, as the dashboard reads it: alice's acknowledgement on CUBE-D, with the comment.
  const log_ = await page.evaluate(async () => (await fetch('/api/v1/audit?subject_kind=satellite&limit=50')).json());
  const entry = log_.find((e) => e.action === 'alarm.acknowledge');
  assert(entry && entry.actor === 'alice' && /^tracking_too_old:satellite:\d+$/.test(entry.detail.key) && entry.detail.comment === 'provider feed restarted, ticket 4711', `the audit log has it: ${JSON.stringify(entry)}`);
  log(`acknowledged by alice, audited as ${entry.action} of ${entry.subject_kind} #${entry.subject_id}`);
  expectClean(problems, [SIGNED_OUT]);

  // dana (viewer) sees the banner on her first page; she may not acknowledge.
  const { page: dp, problems: dProblems } = await newPage(browser);
  await signIn(dp, 'dana', '/#/week');
  await ready(dp, 'week');
  await dp.locator('#alarms .alarms-head', { hasText: '1 active alarm: 1 warning' }).waitFor();
  const button = dp.locator('#alarms').getByRole('button', { name: /^Acknowledge CUBE-E/ });
  assert(await button.isDisabled(), 'a viewer may not acknowledge');
  assert(/operator role/.test((await button.getAttribute('title')) || ''), 'the button says which role it needs');
  log('dana sees the banner, her Acknowledge is disabled');
  expectClean(dProblems, [SIGNED_OUT]);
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
