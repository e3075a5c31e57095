// One stored model's Reeb charts: the mesh coloured by chart (disks warm, annuli cool), the
// counts, the Reeb graph, a table of charts whose ticks choose the λ(ρ) curves plotted.
import { chartMesh } from "./chart_mesh.js";
import { coloursByType, cssColour } from "./chart_colours.js";
import { blankCanvas, MeshView } from "./mesh_view.js";
import { drawReebGraph } from "./reeb_graph_svg.js";
import { drawSignatures } from "./signature_plot.js";
import { clearError, showError } from "./error_line.js";

export class ModelView {
  constructor(renderer, section) {
    this.renderer = renderer;
    this.section = section;
    this.view = null;
  }

  // Shown at once while the model is analysed, so that it can be scrolled into sight.
  loading(collection, id) {
    this.#dispose();
    this.section.hidden = false;
    Object.assign(this.section.dataset, { state: "loading", collection, id });
    clearError(this.section.querySelector("#model-error"));
    this.section.querySelector("#model-title").textContent = `${id} (analysing…)`;
  }

  failed(error) {
    this.section.dataset.state = "failed";
    showError(this.section.querySelector("#model-error"), error);
  }

  // Whether it shows (or is loading) that model.
  shows(collection, id) {
    return !this.section.hidden && this.section.dataset.collection === collection && this.section.dataset.id === id;
  }

  clear() {
    this.#dispose();
    this.section.hidden = true;
    for (const key of ["state", "collection", "id"]) delete this.section.dataset[key];
  }

  #dispose() {
    this.view?.dispose();
    this.view = null;
    const $ = (selector) => this.section.querySelector(selector);
    blankCanvas($("#model-canvas"));
    for (const part of ["#reeb-graph", "#signature-plot", "#chart-table tbody"]) $(part).replaceChildren();
    $("#chart-counts").textContent = "";
  }

  show(model) {
    this.#dispose();
    const $ = (selector) => this.section.querySelector(selector);
    const colours = coloursByType(model.geometry.chart_types);
    this.section.hidden = false;
    $("#model-title").textContent = `${model.id}${model.label ? ` (${model.label})` : ""}`;
    const disks = model.charts.filter((c) => c.type === "disk").length;
    const counts = $("#chart-counts");
    counts.textContent = `${model.charts.length} charts: ${disks} disks, ${model.charts.length - disks} annuli; ` +
      `genus ${model.genus}, ${model.vertices} vertices, ${model.reeb_graph.nodes.length} Reeb graph nodes`;
    Object.assign(counts.dataset, { charts: model.charts.length, disks, annuli: model.charts.length - disks });
    this.view = new MeshView(this.renderer, $("#model-canvas"), chartMesh(model.geometry, (c) => colours[c]), { interactive: true });
    drawReebGraph($("#reeb-graph"), model.reeb_graph, colours);
    this.#fillTable($("#chart-table tbody"), model, colours);
    this.section.dataset.state = "ready";
  }

  #fillTable(body, model, colours) {
    const plot = () => {
      const chosen = [...body.querySelectorAll("input:checked")].map((box) => model.charts[Number(box.value)]);
      drawSignatures(this.section.querySelector("#signature-plot"), chosen, colours);
    };
    body.replaceChildren(
      ...model.charts.map((chart, i) => {
        const row = document.createElement("tr");
        row.className = `chart ${chart.type}`;
        row.innerHTML = `<td><input type="checkbox" value="${i}"${i < 3 ? " checked" : ""}></td>` +
          `<td><span class="swatch" style="background:${cssColour(colours[i])}"></span>${chart.id}</td>` +
          `<td>${chart.type}</td><td>${(100 * chart.area_ratio).toFixed(1)} %</td>` +
          `<td>${chart.signature[63].toFixed(3)}</td>`;
        row.querySelector("input").addEventListener("change", plot);
        return row;
      }),
    );
    plot();
  }
}
