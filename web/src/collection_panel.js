// The chosen collection: its size and settings, its models page by page (collection_browser.js),
// meshes added many at once (mesh_import.js), and deleting it, after a confirmation (admin key).
import { CollectionBrowser } from "./collection_browser.js";
import { clearError, showError } from "./error_line.js";
import { MeshImport } from "./mesh_import.js";

export class CollectionPanel {
  constructor({ api, section, onCharts, onModelDeleted, onImported, onDeleted }) {
    this.api = api;
    this.section = section;
    this.name = "";
    this.browser = new CollectionBrowser({ api, element: this.#part("#model-browser"), onCharts, onDeleted: onModelDeleted });
    this.importer = new MeshImport({ api, element: this.#part("#mesh-import"), onImported });
    this.onDeleted = onDeleted;
    this.#part("#delete-collection").addEventListener("click", () => this.#delete());
  }

  // Another collection (or none): its first page of models.
  open(collection) {
    this.name = collection?.name ?? "";
    this.section.hidden = !collection;
    clearError(this.#part("#collection-error"));
    this.importer.setCollection(this.name);
    if (!collection) {
      this.browser.close();
      return Promise.resolve();
    }
    this.describe(collection);
    return this.browser.open(this.name);
  }

  // The same collection with new counts or settings.
  describe(collection) {
    this.section.dataset.collection = collection.name;
    this.#part("#collection-name").textContent = collection.name;
    this.#part("#collection-summary").textContent =
      `${collection.models} models, created ${collection.created_at?.replace("T", " ").replace("Z", " UTC") ?? "?"}`;
    this.#part("#collection-settings").replaceChildren(...Object.entries(collection.settings ?? {}).map(settingRow));
  }

  async #delete() {
    const name = this.name;
    if (!confirm(`Delete the collection ${name} and all its models? This cannot be undone.`)) return;
    clearError(this.#part("#collection-error"));
    try {
      await this.api.deleteCollection(name);
      await this.onDeleted(name);
    } catch (error) {
      showError(this.#part("#collection-error"), error);
    }
  }

  #part(selector) {
    return this.section.querySelector(selector);
  }
}

function settingRow([name, value]) {
  const row = document.createElement("tr");
  row.dataset.setting = name;
  row.innerHTML = "<th></th><td></td>";
  row.querySelector("th").textContent = name;
  row.querySelector("td").textContent = String(value);
  return row;
}
