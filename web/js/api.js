// The dragfleet HTTP API: fetch with RFC 9457 problems turned into ApiError (title, detail,
// field), the operator's name sent as X-Dragfleet-User on write actions.

const OPERATOR_KEY = 'dragfleet.operator';

export class ApiError extends Error {
  constructor(status, problem, path) {
    const title = problem.title || (status ? `HTTP ${status}` : 'Request failed');
    super(problem.detail ? `${title}: ${problem.detail}` : title);
    this.status = status;
    this.title = title;
    this.detail = problem.detail || '';
    this.field = problem.field || null;
    this.type = problem.type || null;
    this.path = path;
    /** The whole problem body (some carry more, such as an ingest report). */
    this.problem = problem;
  }
}

/** What the server accepts in X-Dragfleet-User (names it uses itself are reserved). */
export const OPERATOR_PATTERN = /^[A-Za-z0-9._@-]{1,64}$/;
const RESERVED = ['scheduler', 'drift-watch', 'anonymous', 'cli'];

/** Why a name cannot be used as the operator, or null when it can. */
export function operatorProblem(name) {
  const n = (name || '').trim();
  if (!n) return null;
  if (!OPERATOR_PATTERN.test(n)) return 'Use 1 to 64 letters, digits or the characters . _ - @ (no spaces).';
  if (RESERVED.includes(n.toLowerCase())) return `“${n}” is reserved for the service itself; use your own name.`;
  return null;
}

export function operator() {
  try {
    return (localStorage.getItem(OPERATOR_KEY) || '').trim();
  } catch {
    return '';
  }
}

export function setOperator(name) {
  try {
    localStorage.setItem(OPERATOR_KEY, name.trim());
  } catch {
    // Private mode without storage: the name lives in the field only.
  }
}

/** Thrown before a write action when no operator name is set. */
export function requireOperator(action) {
  const name = operator();
  if (!name) {
    throw new ApiError(0, {
      title: 'Operator name needed',
      detail: `Enter your name in the “Operator” field at the top of the page before you ${action}; it is recorded in the audit trail.`,
      field: 'operator',
    });
  }
  const problem = operatorProblem(name);
  if (problem) throw new ApiError(0, { title: 'Operator name not accepted', detail: problem, field: 'operator' });
  return name;
}

/**
 * Call the API. options: method, json (body as JSON), body + contentType (raw), query (object),
 * raw (return the Response), write (send X-Dragfleet-User).
 */
export async function api(path, options = {}) {
  const { method = 'GET', json, body, contentType, query, raw = false, write = method !== 'GET' } = options;
  let url = path;
  if (query) {
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(query)) if (v !== undefined && v !== null && v !== '') q.set(k, v);
    const s = q.toString();
    if (s) url += (url.includes('?') ? '&' : '?') + s;
  }
  const headers = { Accept: 'application/json, application/problem+json' };
  let payload = body;
  if (json !== undefined) {
    headers['Content-Type'] = 'application/json';
    payload = JSON.stringify(json);
  } else if (contentType) {
    headers['Content-Type'] = contentType;
  }
  // An invalid name would make the server refuse the request: it is only sent when valid.
  if (write && operator() && !operatorProblem(operator())) headers['X-Dragfleet-User'] = operator();
  let resp;
  try {
    resp = await fetch(url, { method, headers, body: payload });
  } catch (e) {
    throw new ApiError(0, {
      title: 'Server unreachable',
      detail: `The dashboard could not reach the dragfleet server (${e.message}). Check that it is running and reload the page.`,
    }, path);
  }
  if (!resp.ok) {
    let problem = {};
    const ct = resp.headers.get('content-type') || '';
    try {
      if (ct.includes('json')) problem = await resp.json();
      else problem = { detail: (await resp.text()).slice(0, 500) };
    } catch {
      problem = {};
    }
    if (resp.status === 503 && resp.headers.get('retry-after')) {
      problem.detail = `${problem.detail || 'The server is busy.'} Try again in ${resp.headers.get('retry-after')} s.`;
    }
    throw new ApiError(resp.status, problem, path);
  }
  if (raw) return resp;
  if (resp.status === 204) return null;
  const ct = resp.headers.get('content-type') || '';
  return ct.includes('json') ? resp.json() : resp.text();
}
