// Stored models' analyses (GET .../models/{id}/charts), fetched once per collection and id, at
// most `parallel` at a time: each is an analysis on the daemon, and the daemon has few cores.
export class ModelCache {
  constructor(api, parallel = 2) {
    this.api = api;
    this.parallel = parallel;
    this.running = 0;
    this.waiting = [];
    this.entries = new Map();
  }

  charts(collection, id) {
    const key = `${collection}\u0000${id}`;
    if (!this.entries.has(key)) {
      const entry = this.#whenFree().then(() => this.api.charts(collection, id)).finally(() => this.#release());
      entry.catch(() => this.entries.delete(key));
      this.entries.set(key, entry);
    }
    return this.entries.get(key);
  }

  // Drops what was fetched of a collection (of one model when id is given): its models changed.
  forget(collection, id) {
    for (const key of this.entries.keys()) {
      const [c, i] = key.split("\u0000");
      if (c === collection && (id === undefined || i === id)) this.entries.delete(key);
    }
  }

  #whenFree() {
    if (this.running < this.parallel) {
      ++this.running;
      return Promise.resolve();
    }
    return new Promise((resolve) => this.waiting.push(resolve));
  }

  #release() {
    const next = this.waiting.shift();
    if (next) next();
    else --this.running;
  }
}
