// Stretching signatures λ(ρ) of chosen charts as SVG polylines, ρ = k/64 for k = 1..64, on a
// logarithmic λ axis (annuli can stretch a hundredfold where disks stay near 1).
import { cssColour } from "./chart_colours.js";
import { svgElement } from "./svg.js";

export function drawSignatures(svg, charts, chartColours) {
  svg.replaceChildren();
  const width = Number(svg.getAttribute("width")), height = Number(svg.getAttribute("height"));
  const left = 48, right = 12, top = 10, bottom = 30;
  const values = charts.flatMap((c) => c.signature).filter((v) => v > 0);
  const lo = Math.floor(Math.log10(Math.min(1, ...values, 1) * 0.999));
  const hi = Math.ceil(Math.log10(Math.max(1, ...values) * 1.001));
  const px = (rho) => left + rho * (width - left - right);
  const py = (v) => {
    const l = Math.log10(Math.max(v, 10 ** lo));
    return top + (1 - (l - lo) / (hi - lo || 1)) * (height - top - bottom);
  };
  svg.append(svgElement("rect", { x: left, y: top, width: width - left - right, height: height - top - bottom, fill: "none", stroke: "#999" }));
  for (let e = lo; e <= hi; ++e) {
    svg.append(svgElement("line", { x1: left, x2: width - right, y1: py(10 ** e), y2: py(10 ** e), stroke: "#eee" }));
    svg.append(svgElement("text", { x: left - 6, y: py(10 ** e) + 4, "text-anchor": "end" }, `${10 ** e}`));
  }
  for (const rho of [0, 0.25, 0.5, 0.75, 1])
    svg.append(svgElement("text", { x: px(rho), y: height - bottom + 16, "text-anchor": "middle" }, `${rho}`));
  svg.append(svgElement("text", { x: width - right, y: height - 2, "text-anchor": "end" }, "ρ"));
  for (const chart of charts) {
    const points = chart.signature.map((v, k) => `${px((k + 1) / 64).toFixed(1)},${py(v).toFixed(1)}`);
    const line = svgElement("polyline", {
      points: points.join(" "), fill: "none", stroke: cssColour(chartColours[chart.id]),
      "stroke-width": 2, class: "signature", "data-chart": chart.id,
    });
    line.append(svgElement("title", {}, `chart ${chart.id} (${chart.type})`));
    svg.append(line);
  }
}
