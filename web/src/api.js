// The workbench's JSON API (docs/workbench.md): one session per page, the token of a server
// started with --token carried on every request.

const token = new URLSearchParams(location.search).get('token');

/** A URL of the API with the token in its query (for links and event streams). */
export function url(path) {
  return token ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}` : path;
}

/** An API error: the server's one line. */
export class ApiError extends Error {}

async function request(method, path, body, type = 'application/json') {
  const headers = {};
  if (token) headers.Authorization = `Bearer ${token}`;
  if (body !== undefined) headers['Content-Type'] = type;
  const response = await fetch(path, {
    method,
    headers,
    body: body === undefined || type !== 'application/json' ? body : JSON.stringify(body),
  });
  if (!response.ok) {
    let message = `${response.status} ${response.statusText}`;
    try {
      message = (await response.json()).error || message;
    } catch {}
    throw new ApiError(message);
  }
  const kind = response.headers.get('Content-Type') || '';
  return kind.startsWith('application/json') ? response.json() : response.arrayBuffer();
}

export class Session {
  static async create() {
    const { session } = await request('POST', '/api/sessions');
    return new Session(session);
  }
  constructor(id) {
    this.id = id;
    this.base = `/api/sessions/${id}`;
  }
  meshes() { return request('GET', '/api/meshes'); }
  open(name) { return request('POST', `${this.base}/open`, { name }); }
  upload(file) {
    return request('POST', `${this.base}/upload?name=${encodeURIComponent(file.name)}`, file,
                   'application/octet-stream');
  }
  /** The open mesh: { positions: Float32Array(3V), indices: Uint32Array(3F) }. */
  async mesh() {
    const bytes = await request('GET', `${this.base}/mesh`);
    const magic = new TextDecoder().decode(new Uint8Array(bytes, 0, 8));
    if (magic !== 'RSMESH01') throw new ApiError('the server sent no mesh');
    const [nv, nf] = new Uint32Array(bytes, 8, 2);
    return {
      positions: new Float32Array(bytes, 16, 3 * nv),
      indices: new Uint32Array(bytes, 16 + 12 * nv, 3 * nf),
    };
  }
  /** contour.json's curves as extract joins their points: paths along the surface. */
  paths(contour) { return request('POST', `${this.base}/paths`, contour); }
  submit(job) { return request('POST', `${this.base}/jobs`, job); }
  job(id) { return request('GET', `${this.base}/jobs/${id}`); }
  cancel(id) { return request('DELETE', `${this.base}/jobs/${id}`); }
  async values(id, name) { return new Float32Array(await request('GET', `${this.base}/jobs/${id}/values/${name}`)); }
  file(id, name) { return request('GET', `${this.base}/jobs/${id}/files/${name}`); }
  fileUrl(id, name) { return url(`${this.base}/jobs/${id}/files/${name}`); }
  /** Calls onEvent with the job's state until it finishes; resolves with the last. */
  follow(id, onEvent) {
    return new Promise((resolve) => {
      const events = new EventSource(url(`${this.base}/jobs/${id}/events`));
      events.onmessage = (message) => {
        const job = JSON.parse(message.data);
        onEvent(job);
        if (job.state !== 'queued' && job.state !== 'running') {
          events.close();
          resolve(job);
        }
      };
      events.onerror = async () => {  // the stream broke: ask until the job finishes
        events.close();
        for (;;) {
          const job = await this.job(id);
          onEvent(job);
          if (job.state !== 'queued' && job.state !== 'running') return resolve(job);
          await new Promise((wake) => setTimeout(wake, 500));
        }
      };
    });
  }
}
