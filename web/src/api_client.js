// The daemon's HTTP API as the page uses it. The key lives in this object only (never in
// localStorage or a cookie), and is sent as "Authorization: Bearer KEY" when set.
export class ApiClient {
  constructor() {
    this.key = "";
  }

  async request(path, options = {}) {
    const headers = { ...(options.headers ?? {}) };
    if (this.key) headers.Authorization = `Bearer ${this.key}`;
    const response = await fetch(path, { ...options, headers });
    const body = await response.json().catch(() => null);
    if (!response.ok) {
      const error = body?.error ?? { code: "http_error", message: `HTTP ${response.status}` };
      throw new Error(`${error.code}: ${error.message}`);
    }
    return body;
  }

  collections() {
    return this.request("/v1/collections");
  }

  models(collection, limit) {
    return this.request(`${collectionPath(collection)}/models?limit=${limit}`);
  }

  // Ranks the collection against a mesh file; the answer's query.geometry is the analysed query.
  search(collection, file, k) {
    const query = `k=${k}&geometry=1&filename=${encodeURIComponent(file.name)}`;
    return this.request(`${collectionPath(collection)}/search?${query}`, {
      method: "POST",
      body: file,
      headers: { "Content-Type": "application/octet-stream" },
    });
  }

  // A stored model's analysed mesh, per-face charts, Reeb graph and signatures.
  charts(collection, id) {
    return this.request(`${collectionPath(collection)}/models/${encodeURIComponent(id)}/charts`);
  }
}

function collectionPath(collection) {
  return `/v1/collections/${encodeURIComponent(collection)}`;
}
