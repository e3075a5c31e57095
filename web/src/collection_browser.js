// A collection's models page by page (in the API's order), each with its stored thumbnail, a
// "charts" button (its model view) and a "delete" button that asks first. The list's
// data-state is "listed" once a page is there and "drawn" once its thumbnails have settled.
import { button } from "./button.js";
import { clearError, showError } from "./error_line.js";
import { thumbnailImage, ThumbnailImages } from "./thumbnail_images.js";

export const PAGE_SIZE = 12;

export class CollectionBrowser {
  constructor({ api, element, onCharts, onDeleted }) {
    this.api = api;
    this.element = element;
    this.handlers = { onCharts, onDeleted };
    this.thumbnails = new ThumbnailImages(api);
    this.collection = "";
    this.offset = 0;
    this.total = 0;
    this.loads = 0;  // a newer load wins over one still waiting for its page
    this.#part(".previous").addEventListener("click", () => this.#turn(-PAGE_SIZE));
    this.#part(".next").addEventListener("click", () => this.#turn(PAGE_SIZE));
  }

  open(collection) {
    this.collection = collection;
    this.offset = 0;
    return this.load();
  }

  // No collection: nothing listed, no thumbnail kept, no page still on its way.
  close() {
    ++this.loads;
    this.collection = "";
    this.thumbnails.replace();
    this.#part(".models").replaceChildren();
  }

  async load() {
    const load = ++this.loads, list = this.#part(".models");
    list.dataset.state = "loading";
    clearError(this.#part(".browser-error"));
    try {
      const page = await this.api.models(this.collection, this.offset, PAGE_SIZE);
      if (load !== this.loads) return;
      if (!page.results.length && this.offset > 0) return this.#turn(-PAGE_SIZE);  // its last model went
      this.total = page.total;
      this.thumbnails.replace();
      list.replaceChildren(...page.results.map((model) => this.#item(model)));
      list.dataset.offset = this.offset;
      list.dataset.state = "listed";
      this.#showNavigation(page.results.length);
      await Promise.all([...list.querySelectorAll("li")].map((item) =>
        this.thumbnails.show(item.querySelector("img"), this.collection, item.dataset.id)));
      if (load === this.loads) list.dataset.state = "drawn";
    } catch (error) {
      if (load !== this.loads) return;
      this.thumbnails.replace();
      list.replaceChildren();
      list.dataset.state = "failed";
      showError(this.#part(".browser-error"), error);
    }
  }

  #turn(step) {
    this.offset = Math.max(0, Math.min(this.offset + step, Math.max(0, this.total - 1)));
    return this.load();
  }

  #item(model) {
    const item = document.createElement("li");
    item.className = "model";
    item.dataset.id = model.id;
    const text = document.createElement("div");
    text.className = "text";
    text.innerHTML = `<b class="id"></b><br><span class="label"></span><br><span class="facts"></span>`;
    text.querySelector(".id").textContent = model.id;
    text.querySelector(".label").textContent = model.label ?? "";
    text.querySelector(".facts").textContent = `${model.vertices} vertices, ${model.chart_count} charts`;
    const actions = document.createElement("div");
    actions.append(button("charts", "charts", () => this.handlers.onCharts(model.id)),
      button("delete", "delete", () => this.#delete(model.id)));
    item.append(thumbnailImage(model.id), text, actions);
    return item;
  }

  async #delete(id) {
    if (!confirm(`Delete the model ${id} from ${this.collection}? Its mesh and charts leave the index.`)) return;
    const collection = this.collection;
    try {
      await this.api.deleteModel(collection, id);
      this.handlers.onDeleted(collection, id);
      await this.load();
    } catch (error) {
      showError(this.#part(".browser-error"), error);
    }
  }

  #showNavigation(count) {
    const first = count ? this.offset + 1 : 0;
    this.#part(".page-text").textContent = `${first}–${this.offset + count} of ${this.total}`;
    this.#part(".previous").disabled = this.offset === 0;
    this.#part(".next").disabled = this.offset + count >= this.total;
  }

  #part(selector) {
    return this.element.querySelector(selector);
  }
}
