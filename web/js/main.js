// The dashboard shell: the sign-in view until the browser is signed in, then the page of the hash
// route (routes.js) with who is signed in and a Sign out button in the header, and the alarm
// banner above every page (alarms.js); errors in words instead of a blank page. It imports the
// pages; nothing imports it.

import { refreshAlarms, startAlarms, stopAlarms } from './alarms.js';
import { api } from './api.js';
import { disposeCharts } from './charts.js';
import { errorBox, field, h, replace } from './dom.js';
import { ROUTES, currentRoute } from './routes.js';
import { hasRole, loadSession, onSessionChange, session, signIn, signOut } from './session.js';

/** Each page's module, loaded when first shown (the only place that imports pages). */
const PAGES = {
  fleet: () => import('./pages/fleet.js'),
  week: () => import('./pages/week.js'),
  satellite: () => import('./pages/satellite.js'),
  formation: () => import('./pages/formation.js'),
  plan: () => import('./pages/plan.js'),
  tracking: () => import('./pages/tracking.js'),
  jobs: () => import('./pages/jobs.js'),
  feasibility: () => import('./pages/feasibility.js'),
  accounts: () => import('./pages/accounts.js'),
  password: () => import('./pages/password.js'),
};

const main = document.getElementById('main');
const banner = document.getElementById('banner');
let generation = 0;

function showBanner(err) {
  replace(banner, errorBox(err, 'Unexpected error'), h('button', { type: 'button', onclick: () => (banner.hidden = true) }, 'Dismiss'));
  banner.hidden = false;
}

/** The sign-in view: the only thing in <main> while signed out. */
function renderSignIn() {
  ++generation;
  disposeCharts();
  document.title = 'Sign in · dragfleet';
  const name = h('input', { id: 'sign-in-name', name: 'username', autocomplete: 'username', required: true, spellcheck: 'false', maxlength: '64', autocapitalize: 'none' });
  const password = h('input', { id: 'sign-in-password', name: 'password', type: 'password', autocomplete: 'current-password', required: true });
  const submit = h('button', { type: 'submit', class: 'primary' }, 'Sign in');
  const error = h('div', { id: 'sign-in-error', class: 'sign-in-error', 'aria-live': 'assertive' });
  const form = h(
    'form',
    { class: 'card sign-in', id: 'sign-in', 'aria-labelledby': 'sign-in-title', 'aria-describedby': 'sign-in-error', novalidate: true },
    h('h1', { id: 'sign-in-title', tabindex: '-1' }, 'Sign in to dragfleet'),
    h('p', { class: 'hint' }, 'Use the name and password an administrator gave you. What you do is recorded in the audit trail under that name.'),
    field('Name', name),
    field('Password', password),
    h('div', { class: 'row' }, submit),
    error
  );
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    replace(error);
    if (!name.value.trim() || !password.value) {
      replace(error, h('p', { class: 'error', role: 'alert' }, 'Enter your name and your password.'));
      (name.value.trim() ? password : name).focus();
      return;
    }
    submit.disabled = true;
    submit.textContent = 'Signing in…';
    try {
      await signIn(name.value.trim(), password.value);
    } catch (err) {
      password.value = '';
      replace(error, err.status === 401 ? h('p', { class: 'error', role: 'alert' }, 'The name or the password is wrong.') : errorBox(err, 'Not signed in'));
      password.focus();
    } finally {
      submit.disabled = false;
      submit.textContent = 'Sign in';
    }
  });
  replace(main, form);
  main.dataset.page = 'sign-in';
  main.dataset.ready = 'true';
  name.focus();
}

/** The header: who is signed in, with which role, and Sign out; the navigation only then. */
function showSession(s) {
  const area = document.getElementById('session');
  const nav = document.querySelector('header.top nav');
  document.body.dataset.signedIn = s ? 'true' : 'false';
  if (!s) {
    area.hidden = true;
    nav.hidden = true;
    stopAlarms();
    return;
  }
  startAlarms(document.getElementById('alarms'));
  replace(document.getElementById('session-who'), h('strong', {}, s.name), ` · ${s.role}`);
  // Pages for a role (Accounts: admins) are in the navigation only for it.
  for (const li of nav.querySelectorAll('li[data-role]')) li.hidden = !hasRole(li.dataset.role);
  area.hidden = false;
  nav.hidden = false;
}

async function render() {
  if (!session()) {
    renderSignIn();
    return;
  }
  const gen = ++generation;
  const { page, params } = currentRoute();
  const title = ROUTES[page];
  document.title = `${title} · dragfleet`;
  for (const a of document.querySelectorAll('nav a[data-page]')) {
    if (a.dataset.page === page) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
  disposeCharts();
  // A page change is often the next step after an action elsewhere: the banner catches up.
  refreshAlarms();
  const heading = h('h1', { tabindex: '-1' }, title);
  const body = h('div', { class: 'page-body' }, h('p', { class: 'loading', role: 'status' }, 'Loading…'));
  replace(main, heading, body);
  edited = false;
  main.dataset.page = page;
  main.dataset.ready = 'false';
  try {
    const mod = await PAGES[page]();
    if (gen !== generation) return;
    replace(body);
    await mod.render(body, params, { heading });
  } catch (e) {
    if (gen !== generation) return;
    console.warn('page failed', e);
    body.append(
      errorBox(e, `The ${title} page could not be shown`),
      h('button', { type: 'button', onclick: () => render() }, 'Try again')
    );
  } finally {
    if (gen === generation) main.dataset.ready = 'true';
  }
}

// Live refresh: the page is shown again every LIVE_MS while the box is ticked (kept per browser),
// the tab is visible, and nothing on the page was edited since it was shown (a form being filled
// in is never wiped).
const LIVE_MS = 20000;
let edited = false;
main.addEventListener('input', () => {
  edited = true;
});
let liveStarted = false;
function startLive() {
  const box = document.getElementById('live-refresh');
  if (!box || liveStarted) return;
  liveStarted = true;
  box.checked = localStorage.getItem('dragfleet.live') === '1';
  box.addEventListener('change', () => localStorage.setItem('dragfleet.live', box.checked ? '1' : '0'));
  setInterval(() => {
    if (!box.checked || !session() || document.hidden || edited) return;
    const focused = document.activeElement;
    if (focused && main.contains(focused) && /^(INPUT|SELECT|TEXTAREA)$/.test(focused.tagName)) return;
    if (main.dataset.ready !== 'true') return;
    const y = window.scrollY;
    render().then(() => window.scrollTo(0, y));
  }, LIVE_MS);
}

async function serverStatus() {
  const el = document.getElementById('server-status');
  try {
    const r = await api('/readyz');
    el.textContent = `server ${r.status} (${r.database})`;
  } catch (e) {
    el.textContent = `server not ready: ${e.title || e.message}`;
  }
}

window.addEventListener('error', (e) => {
  // A ResizeObserver that could not deliver every notification in one frame (charts resizing as a
  // page is replaced) is reported as an error event; it is harmless and not the operator's concern.
  if (/ResizeObserver loop/.test(e.message || '')) return;
  showBanner(e.error || { title: 'Script error', detail: e.message });
});
window.addEventListener('unhandledrejection', (e) => showBanner(e.reason || { title: 'Unhandled error' }));
window.addEventListener('hashchange', () => {
  if (session() && (location.hash.startsWith('#/') || location.hash === '')) {
    render().then(() => main.querySelector('h1')?.focus());
  }
});
document.querySelector('.skip')?.addEventListener('click', (e) => {
  e.preventDefault();
  main.focus();
});

// Signing in shows the page of the current address; signing out (or a 401) the sign-in view.
let booted = false;
onSessionChange((now, before) => {
  showSession(now);
  if (booted && (!!now !== !!before || (now && before && now.name !== before.name))) {
    render().then(() => session() && main.querySelector('h1')?.focus());
  }
});
document.getElementById('sign-out').addEventListener('click', async (e) => {
  const b = e.currentTarget;
  b.disabled = true;
  try {
    await signOut();
  } catch (err) {
    // Signed out here whatever the server answered; a failure is worth a word.
    showBanner(err);
  } finally {
    b.disabled = false;
  }
});

async function start() {
  serverStatus();
  try {
    await loadSession();
  } catch (e) {
    replace(
      main,
      h('h1', {}, 'dragfleet'),
      errorBox(e, 'Who is signed in could not be found out'),
      h('button', { type: 'button', onclick: () => start() }, 'Try again')
    );
    main.dataset.ready = 'true';
    return;
  }
  booted = true;
  showSession(session());
  startLive();
  render();
}

start();
