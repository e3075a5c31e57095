// The query of the last search as the daemon analysed it: its mesh coloured by chart (disks
// warm, annuli cool, as in a model's view), turned by dragging, and what the analysis found.
import { chartMesh } from "./chart_mesh.js";
import { coloursByType } from "./chart_colours.js";
import { MeshView } from "./mesh_view.js";

export class QueryView {
  constructor(renderer, figure) {
    this.renderer = renderer;
    this.figure = figure;
    this.view = null;
  }

  // query: the search answer's `query` (geometry may be missing if it was too large to send).
  show(fileName, query) {
    this.clear();
    const canvas = this.figure.querySelector("canvas");
    const caption = this.figure.querySelector("figcaption");
    const repairs = (query.repairs ?? []).map((r) => r.kind).join(", ");
    caption.textContent = `${fileName}: ${query.vertices} vertices, ${query.faces} faces, genus ${query.genus}; ` +
      `${query.charts} charts (${query.disks} disks, ${query.annuli} annuli)` +
      (repairs ? `; repaired: ${repairs}` : "") + (query.geometry ? "" : "; too large to draw");
    Object.assign(this.figure.dataset, { vertices: query.vertices, charts: query.charts });
    this.figure.hidden = false;
    canvas.hidden = !query.geometry;
    if (query.geometry) {
      const colours = coloursByType(query.geometry.chart_types);
      this.view = new MeshView(this.renderer, canvas, chartMesh(query.geometry, (c) => colours[c]), { interactive: true });
    }
  }

  clear() {
    this.view?.dispose();
    this.view = null;
    this.figure.hidden = true;
  }
}
