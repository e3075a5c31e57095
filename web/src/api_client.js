// The daemon's HTTP API as the page uses it. The key lives in this object only (never in
// localStorage or a cookie), and is sent as "Authorization: Bearer KEY" when set.
import { ApiError } from "./api_error.js";
import { sendWithProgress } from "./xhr_upload.js";

export class ApiClient {
  constructor() {
    this.key = "";
  }

  headers(extra = {}) {
    return this.key ? { ...extra, Authorization: `Bearer ${this.key}` } : { ...extra };
  }

  async request(path, options = {}) {
    const response = await fetch(path, { ...options, headers: this.headers(options.headers) });
    const body = await response.json().catch(() => null);
    if (!response.ok) throw ApiError.fromAnswer(response.status, body);
    return body;
  }

  collections() {
    return this.request("/v1/collections");
  }

  // settings: only those chosen; the daemon gives the others its defaults.
  createCollection(name, settings) {
    return this.request("/v1/collections", {
      method: "POST",
      body: JSON.stringify({ name, settings }),
      headers: { "Content-Type": "application/json" },
    });
  }

  deleteCollection(collection) {
    return this.request(collectionPath(collection), { method: "DELETE" });
  }

  models(collection, offset, limit) {
    return this.request(`${collectionPath(collection)}/models?offset=${offset}&limit=${limit}`);
  }

  deleteModel(collection, id) {
    return this.request(modelPath(collection, id), { method: "DELETE" });
  }

  // Ranks the collection against a mesh file; with geometry, the answer's query.geometry is the
  // analysed query. mode "partial" ranks the models by how well they contain the query (a part
  // of a shape); "global", the daemon's default, is not sent. onProgress hears the upload and
  // the wait (xhr_upload.js).
  search(collection, file, k, { geometry = true, mode = "global", onProgress, signal } = {}) {
    const query = `k=${k}${geometry ? "&geometry=1" : ""}${mode === "partial" ? "&mode=partial" : ""}` +
      `&filename=${encodeURIComponent(file.name)}`;
    return sendWithProgress("POST", `${collectionPath(collection)}/search?${query}`, file, {
      headers: this.headers({ "Content-Type": "application/octet-stream" }), onProgress, signal,
    });
  }

  // Many meshes in one multipart body; answered with a task to follow (task()).
  importMeshes(collection, files, { onProgress } = {}) {
    const form = new FormData();
    for (const file of files) form.append("mesh", file, file.name);
    return sendWithProgress("POST", `${collectionPath(collection)}/import`, form, { headers: this.headers(), onProgress });
  }

  task(id) {
    return this.request(`/v1/tasks/${encodeURIComponent(id)}`);
  }

  // A stored model's analysed mesh, per-face charts, Reeb graph and signatures.
  charts(collection, id) {
    return this.request(`${modelPath(collection, id)}/charts`);
  }

  // The stored thumbnail as a Blob: an <img src> could not send the key.
  async thumbnail(collection, id, signal) {
    const response = await fetch(`${modelPath(collection, id)}/thumbnail.png`, { headers: this.headers(), signal });
    if (!response.ok) throw ApiError.fromAnswer(response.status, await response.json().catch(() => null));
    return response.blob();
  }
}

function collectionPath(collection) {
  return `/v1/collections/${encodeURIComponent(collection)}`;
}

function modelPath(collection, id) {
  return `${collectionPath(collection)}/models/${encodeURIComponent(id)}`;
}
