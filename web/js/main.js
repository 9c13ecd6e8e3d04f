// The dashboard shell: hash routes (#/fleet, #/formation?id=1, ...), the operator's name, errors in
// words instead of a blank page.

import { api, operator, operatorProblem, setOperator } from './api.js';
import { disposeCharts } from './charts.js';
import { errorBox, h, replace } from './dom.js';

const PAGES = {
  fleet: { title: 'Fleet', load: () => import('./pages/fleet.js') },
  formation: { title: 'Formation', load: () => import('./pages/formation.js') },
  plan: { title: 'Plan', load: () => import('./pages/plan.js') },
  tracking: { title: 'Tracking upload', load: () => import('./pages/tracking.js') },
  jobs: { title: 'Jobs', load: () => import('./pages/jobs.js') },
  feasibility: { title: 'Feasibility explorer', load: () => import('./pages/feasibility.js') },
};

const main = document.getElementById('main');
const banner = document.getElementById('banner');
let generation = 0;

/** The current route: {page, params}. */
export function currentRoute() {
  const hash = location.hash.replace(/^#\/?/, '');
  const [name, query = ''] = hash.split('?');
  const page = PAGES[name] ? name : 'fleet';
  return { page, params: Object.fromEntries(new URLSearchParams(query)) };
}

/** Link to a page with parameters. */
export function href(page, params = {}) {
  const q = new URLSearchParams(Object.entries(params).filter(([, v]) => v !== undefined && v !== null && v !== ''));
  const s = q.toString();
  return `#/${page}${s ? `?${s}` : ''}`;
}

/** Update the current page's parameters in the address bar without re-rendering. */
export function setParams(params) {
  const { page } = currentRoute();
  history.replaceState(null, '', href(page, params));
}

function showBanner(err) {
  replace(banner, errorBox(err, 'Unexpected error'), h('button', { type: 'button', onclick: () => (banner.hidden = true) }, 'Dismiss'));
  banner.hidden = false;
}

async function render() {
  const gen = ++generation;
  const { page, params } = currentRoute();
  const def = PAGES[page];
  document.title = `${def.title} · dragfleet`;
  for (const a of document.querySelectorAll('nav a[data-page]')) {
    if (a.dataset.page === page) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
  disposeCharts();
  const heading = h('h1', { tabindex: '-1' }, def.title);
  const body = h('div', { class: 'page-body' }, h('p', { class: 'loading', role: 'status' }, 'Loading…'));
  replace(main, heading, body);
  main.dataset.page = page;
  main.dataset.ready = 'false';
  try {
    const mod = await def.load();
    if (gen !== generation) return;
    replace(body);
    await mod.render(body, params, { heading });
  } catch (e) {
    if (gen !== generation) return;
    console.warn('page failed', e);
    body.append(
      errorBox(e, `The ${def.title} page could not be shown`),
      h('button', { type: 'button', onclick: () => render() }, 'Try again')
    );
  } finally {
    if (gen === generation) main.dataset.ready = 'true';
  }
}

function setupOperator() {
  const input = document.getElementById('operator');
  input.value = operator();
  const save = () => {
    setOperator(input.value);
    const note = document.getElementById('operator-note');
    const name = input.value.trim();
    const problem = operatorProblem(name);
    if (problem) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
    note.textContent = problem || (name ? `Write actions are recorded as “${name}”.` : 'Enter your name to approve and export.');
  };
  input.addEventListener('input', save);
  input.addEventListener('change', save);
  save();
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

window.addEventListener('error', (e) => showBanner(e.error || { title: 'Script error', detail: e.message }));
window.addEventListener('unhandledrejection', (e) => showBanner(e.reason || { title: 'Unhandled error' }));
window.addEventListener('hashchange', () => {
  if (location.hash.startsWith('#/') || location.hash === '') {
    render().then(() => main.querySelector('h1')?.focus());
  }
});
document.querySelector('.skip')?.addEventListener('click', (e) => {
  e.preventDefault();
  main.focus();
});

setupOperator();
serverStatus();
render();
