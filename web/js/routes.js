// Hash routes of the dashboard (#/fleet, #/formation?id=1, ...): the pages there are, the current
// route, links to pages, and the current page's parameters in the address bar. Used by the shell
// (main.js) and by the pages, which never import the shell.

/** Every page, by route name, with its title; an unknown route shows the first (the fleet). */
export const ROUTES = {
  fleet: 'Fleet',
  week: 'Week view',
  satellite: 'Satellite',
  formation: 'Formation',
  plan: 'Plan',
  tracking: 'Tracking upload',
  jobs: 'Jobs',
  feasibility: 'Feasibility explorer',
  accounts: 'Accounts',
  password: 'Your password',
};

const DEFAULT_PAGE = 'fleet';

/** The current route: {page, params}. */
export function currentRoute() {
  const hash = location.hash.replace(/^#\/?/, '');
  const [name, query = ''] = hash.split('?');
  const page = Object.hasOwn(ROUTES, name) ? name : DEFAULT_PAGE;
  return { page, params: Object.fromEntries(new URLSearchParams(query)) };
}

/** Link to a page with parameters (empty ones left out). */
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
