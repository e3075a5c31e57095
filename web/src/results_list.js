// The ranked results of a search: rank, id, label, distance with its two parts (the charts'
// matching, and the spectra's distance when the collection has spectra), a small 3D view coloured
// like the match (filled in as each model's charts arrive), and buttons for the match and chart
// views.
import { chartMesh } from "./chart_mesh.js";
import { matchColours } from "./match_colours.js";
import { MeshView } from "./mesh_view.js";

export function showResults(list, results, { onCompare, onCharts }) {
  list.replaceChildren();
  return results.map((result, rank) => {
    const item = document.createElement("li");
    item.className = "result";
    item.dataset.id = result.id;
    const canvas = document.createElement("canvas");
    canvas.width = canvas.height = 96;
    canvas.className = "thumbnail";
    const text = document.createElement("div");
    text.className = "text";
    text.innerHTML =
      `<b class="id"></b> <span class="label"></span><br><span class="distance"></span>` +
      `<br><span class="parts"></span>`;
    text.querySelector(".id").textContent = result.id;
    text.querySelector(".label").textContent = result.label ? `(${result.label})` : "";
    text.querySelector(".distance").textContent = `distance ${result.distance.toFixed(4)}`;
    text.querySelector(".distance").dataset.value = result.distance;
    const spectral = result.spectral == null ? "" : ` · spectral ${result.spectral.toFixed(4)}`;
    text.querySelector(".parts").textContent = `rcu ${result.rcu.toFixed(4)}${spectral}`;
    const compare = button("compare", () => onCompare(result, rank));
    compare.className = "compare";
    const charts = button("charts", () => onCharts(result.id));
    charts.className = "charts";
    item.append(canvas, text, compare, charts);
    list.append(item);
    return canvas;
  });
}

// Draws a result's thumbnail once its analysis is there; marks the canvas when done.
export function drawThumbnail(renderer, canvas, model, result) {
  const colours = matchColours(result.matches);
  const view = new MeshView(renderer, canvas, chartMesh(model.geometry, colours.model));
  view.dispose();
  canvas.dataset.drawn = "true";
}

function button(label, onClick) {
  const b = document.createElement("button");
  b.textContent = label;
  b.addEventListener("click", onClick);
  return b;
}
