// Query and result side by side (the paper's figures 6 and 7): matched charts in the same colour
// on both, unmatched charts grey, and a legend of the matched pairs with their distances. After a
// partial search (the query is a part of a shape) it shows where the part sits in the model: the
// matched region (every model chart of a match) in one colour, the rest of the model grey, and
// the part's matched charts in that colour too. Beside the charts, the parts of the distance
// (charts, spectrum, rigid shape) and the weights the search fused them with.
import { chartMesh } from "./chart_mesh.js";
import { cssColour, MATCHED_REGION, pairColour, UNMATCHED } from "./chart_colours.js";
import { matchColours, regionColours } from "./match_colours.js";
import { blankCanvas, MeshView } from "./mesh_view.js";
import { clearError, showError } from "./error_line.js";
import { distanceParts, weightsText } from "./distance_parts.js";

const HINTS = {
  global: "Matched charts have the same colour on both sides; unmatched charts are grey. Drag to turn.",
  partial: "The matched region of the model, where the part sits, is coloured, and so are the part's " +
    "matched charts; the rest is grey. Drag to turn.",
};

export class MatchView {
  constructor(renderer, section) {
    this.renderer = renderer;
    this.section = section;
    this.views = [];
  }

  // Shown at once while the result's charts are fetched, so that it can be scrolled into sight.
  loading(result) {
    this.#dispose();
    this.section.hidden = false;
    this.section.dataset.state = "loading";
    this.section.dataset.id = result.id;
    delete this.section.dataset.mode;
    clearError(this.section.querySelector("#match-error"));
    this.section.querySelector("#match-title").textContent = `${result.id} (loading its charts…)`;
    this.section.querySelector("#match-legend").replaceChildren();
    this.section.querySelector("#match-terms").replaceChildren();
  }

  failed(error) {
    this.section.dataset.state = "failed";
    showError(this.section.querySelector("#match-error"), error);
  }

  clear() {
    this.#dispose();
    this.section.hidden = true;
    delete this.section.dataset.state;
    delete this.section.dataset.id;
    delete this.section.dataset.mode;
  }

  #dispose() {
    for (const v of this.views) v.dispose();
    this.views = [];
    for (const canvas of this.section.querySelectorAll("canvas")) {
      blankCanvas(canvas);
      for (const name of ["matchedCharts", "greyCharts", "colours"]) delete canvas.dataset[name];
    }
  }

  // mode: the search's, "global" or "partial"; weights: the answer's (what it ranked with).
  show(queryGeometry, model, result, mode = "global", weights = null) {
    this.#dispose();
    const partial = mode === "partial";
    const colours = partial ? regionColours(result.matches) : matchColours(result.matches);
    const $ = (selector) => this.section.querySelector(selector);
    this.section.hidden = false;
    this.section.dataset.id = result.id;
    this.section.dataset.mode = partial ? "partial" : "global";
    $("#match-title").textContent = `${result.id} (distance ${result.distance.toFixed(4)})`;
    $("#match-hint").textContent = HINTS[this.section.dataset.mode];
    $("#match-query-caption").textContent = partial ? "query (the part)" : "query";
    $("#match-result-caption").textContent = `${result.id}${result.label ? ` (${result.label})` : ""}`;
    describeColours($("#match-query"), queryGeometry, colours.query);
    describeColours($("#match-result"), model.geometry, colours.model);
    this.views = [
      new MeshView(this.renderer, $("#match-query"), chartMesh(queryGeometry, colours.query), { interactive: true }),
      new MeshView(this.renderer, $("#match-result"), chartMesh(model.geometry, colours.model), { interactive: true }),
    ];
    const pairs = result.matches.map((m, k) => {
      const item = document.createElement("li");
      item.className = "pair";
      item.dataset.queryChart = m.query_chart;
      item.dataset.modelChart = m.model_chart;
      const type = queryGeometry.chart_types[m.query_chart] ?? "";
      item.append(swatch(partial ? MATCHED_REGION : pairColour(k)),
        `query ${m.query_chart} ↔ ${m.model_chart} ${type}, ${m.distance.toFixed(4)}`);
      return item;
    });
    $("#match-terms").replaceChildren(...termItems(result, weights));
    $("#match-legend").replaceChildren(...(partial ? [regionItem(result.matches)] : []), ...pairs);
    this.section.dataset.state = "ready";
  }
}

// What a canvas shows, for whoever reads the page: its charts drawn in colour and those drawn
// grey (chart ids, ascending, space-separated), and the distinct colours of the first.
function describeColours(canvas, geometry, colourOf) {
  const charts = geometry.chart_types.map((_, c) => c);
  const matched = charts.filter((c) => !colourOf(c).equals(UNMATCHED));
  canvas.dataset.matchedCharts = matched.join(" ");
  canvas.dataset.greyCharts = charts.filter((c) => colourOf(c).equals(UNMATCHED)).join(" ");
  canvas.dataset.colours = [...new Set(matched.map((c) => cssColour(colourOf(c))))].join(" ");
}

// One line a part of the distance ("rigid 0.0123"), then the weights they were fused with.
function termItems(result, weights) {
  const items = distanceParts(result).map((p) => {
    const item = document.createElement("li");
    item.className = "term";
    item.dataset.term = p.name;
    item.dataset.value = p.value;
    item.textContent = `${p.shown} ${p.value.toFixed(4)}`;
    return item;
  });
  if (weights) {
    const item = document.createElement("li");
    item.className = "weights";
    item.textContent = weightsText(weights);
    items.push(item);
  }
  return items;
}

// The partial match's first legend line: the matched region and the model charts it is made of.
function regionItem(matches) {
  const charts = [...new Set(matches.map((m) => m.model_chart))].sort((a, b) => a - b);
  const item = document.createElement("li");
  item.className = "region";
  item.append(swatch(MATCHED_REGION), charts.length
    ? `matched region: model charts ${charts.join(", ")} (where the part sits); grey: the rest of the model`
    : "no matched region: no chart of the part was matched");
  return item;
}

function swatch(colour) {
  const span = document.createElement("span");
  span.className = "swatch";
  span.style.background = cssColour(colour);
  return span;
}
