// @ts-check
// The studio's HTTP API (docs/web-api.md): one function per endpoint, and the
// state's wire format. The session is the server's cookie, sent by fetch on
// every same-origin request.

/** @typedef {{n_vertices: number, n_faces: number, closed: boolean, manifold: boolean, position: string, index: string, part: string}} MeshState */
/** @typedef {{joints: number[][], bones: [number, number][], parents: number[], names: string[]}} SkeletonState */
/** @typedef {{index: string, weight: string}} SkinState */
/** @typedef {{id: number, vertices: number, joints: number[], bones: number[]}} PartState */
/**
 * The model's state, as every change answers it (docs/web-api.md, "The state").
 * @typedef {{rev: number, op_ms: number, can_undo: boolean, can_redo: boolean, mesh: MeshState | null,
 *   skeleton: SkeletonState | null, skin: SkinState | null, parts: PartState[], pose: number[][] | null,
 *   keys: number[], merge_snap: number, posed_position?: string, notice?: string}} State
 */
/** @typedef {{canvas: number[], quat: number[], target: number[], scale: number}} View */
/** An operation of POST /api/op: `{op, ...fields}`. @typedef {{op: string} & Record<string, unknown>} OpRequest */

/**
 * A base64 string of little-endian bytes as a typed array.
 * @template {Float32Array | Uint32Array | Uint16Array} T
 * @param {string} s
 * @param {new (buffer: ArrayBuffer) => T} Type
 * @returns {T}
 */
export function decode(s, Type) {
  const bin = atob(s);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

/** The server said the session this page had is gone (X-Rigkit-Session-Expired); reset by `takeExpired`. */
let expired = false;

/** Whether an answer since the last call said the session had expired. */
export function takeExpired() {
  const e = expired;
  expired = false;
  return e;
}

/** An error answer: the server's message, and its status (409: the session expired). */
export class ApiError extends Error {
  /**
   * @param {string} message
   * @param {number} status
   */
  constructor(message, status) {
    super(message);
    this.status = status;
  }
}

/**
 * One request; throws an ApiError with the server's message for a 4xx/5xx answer.
 * @param {string} path
 * @param {{method?: string, json?: unknown, body?: BodyInit, type?: string}} [opts]
 * @returns {Promise<Response>}
 */
export async function request(path, { method = 'GET', json, body, type = 'application/octet-stream' } = {}) {
  /** @type {RequestInit & {headers: Record<string, string>}} */
  const opts = { method, credentials: 'same-origin', headers: {} };
  if (json !== undefined) {
    opts.body = JSON.stringify(json);
    opts.headers['Content-Type'] = 'application/json';
  } else if (body !== undefined) {
    opts.body = body;
    opts.headers['Content-Type'] = type;
  }
  const r = await fetch(path, opts);
  if (r.headers.get('X-Rigkit-Session-Expired') === '1') expired = true;
  if (!r.ok) {
    let msg = `${r.status} ${r.statusText}`;
    try { msg = (await r.json()).error || msg; } catch (e) { /* not JSON */ }
    throw new ApiError(msg, r.status);
  }
  return r;
}

/** @returns {Promise<State>} */
export const getModel = async () => (await request('/api/model')).json();

/**
 * POST /api/op; resolves when the answer's headers arrive (read the state with `.json()`).
 * @param {OpRequest} req
 * @returns {Promise<Response>}
 */
export const postOp = (req) => request('/api/op', { method: 'POST', json: req });

/**
 * GET /api/export.glb: in the rest pose with the animation, or in the current pose.
 * @param {{posed?: boolean, animation?: boolean}} [opts]
 * @returns {Promise<Blob>}
 */
export const exportGlb = async ({ posed = false, animation = true } = {}) =>
  (await request(`/api/export.glb?posed=${posed ? 1 : 0}&animation=${animation ? 1 : 0}`)).blob();

/** @returns {Promise<Blob>} the posed mesh as OBJ */
export const exportObj = async () => (await request('/api/export.obj')).blob();

/**
 * The keyframed animation sampled at `fps` (a read: records nothing).
 * @typedef {{keys: number[], fps: number, frames: number, bones: number, poses: string}} Animation
 * @param {number} fps
 * @returns {Promise<Animation>}
 */
export const getAnimation = async (fps) => (await request(`/api/animation?fps=${fps}`)).json();

/** @returns {Promise<Blob>} */
export const saveSession = async () => (await request('/api/session.json')).blob();

/**
 * @param {string} text a session file
 * @returns {Promise<State>}
 */
export const loadSession = async (text) =>
  (await request('/api/session.json', { method: 'POST', body: text, type: 'application/json' })).json();

/**
 * @param {ArrayBuffer} data a GLB file
 * @returns {Promise<State>}
 */
export const importGlb = async (data) => (await request('/api/import?format=glb', { method: 'POST', body: data })).json();

/**
 * @param {string} obj OBJ text
 * @param {string} [tgf] TGF text
 * @returns {Promise<State>}
 */
export const importObj = async (obj, tgf) => {
  /** @type {{obj: string, tgf?: string}} */
  const json = { obj };
  if (tgf !== undefined) json.tgf = tgf;
  return (await request('/api/import?format=obj', { method: 'POST', json })).json();
};
