// The Reeb graph as a node-link diagram: height is f (minima, the feature points, at the
// bottom), leaves spread left to right in depth-first order and every other node at the mean of
// its neighbours (a Tutte layout). Arc i is chart i and is drawn in that chart's colour.
import { cssColour } from "./chart_colours.js";
import { svgElement } from "./svg.js";

const NODE_COLOURS = { minimum: "#1c71d8", maximum: "#c01c28", saddle: "#222" };

export function drawReebGraph(svg, graph, chartColours) {
  svg.replaceChildren();
  const width = Number(svg.getAttribute("width")), height = Number(svg.getAttribute("height"));
  const margin = 24, top = 56;  // the node legend sits above the graph
  const x = layoutX(graph);
  const fs = graph.nodes.map((n) => n.f);
  const fMin = Math.min(...fs), fMax = Math.max(...fs);
  const px = (i) => margin + x[i] * (width - 2 * margin);
  const py = (i) => height - margin - ((fs[i] - fMin) / (fMax - fMin || 1)) * (height - margin - top);
  graph.arcs.forEach((arc, i) => {
    const line = svgElement("line", {
      x1: px(arc.from), y1: py(arc.from), x2: px(arc.to), y2: py(arc.to),
      stroke: cssColour(chartColours[i]), "stroke-width": 4, class: "arc", "data-chart": i,
    });
    line.append(svgElement("title", {}, `chart ${i}`));
    svg.append(line);
  });
  graph.nodes.forEach((node, i) => {
    const circle = svgElement("circle", {
      cx: px(i), cy: py(i), r: 5, fill: NODE_COLOURS[node.kind] ?? "#222", class: "node",
    });
    circle.append(svgElement("title", {}, `node ${i}: ${node.kind}, f = ${node.f.toFixed(3)}`));
    svg.append(circle);
  });
  let y = 14;
  for (const [kind, colour] of Object.entries(NODE_COLOURS)) {
    svg.append(svgElement("circle", { cx: 8, cy: y - 4, r: 4, fill: colour }));
    svg.append(svgElement("text", { x: 16, y }, kind));
    y += 14;
  }
}

// x in [0, 1] per node.
function layoutX(graph) {
  const n = graph.nodes.length;
  const neighbours = Array.from({ length: n }, () => []);
  for (const arc of graph.arcs) {
    neighbours[arc.from].push(arc.to);
    neighbours[arc.to].push(arc.from);
  }
  const leaves = depthFirstOrder(neighbours).filter((i) => neighbours[i].length <= 1);
  const x = new Array(n).fill(0.5);
  leaves.forEach((leaf, k) => (x[leaf] = leaves.length > 1 ? k / (leaves.length - 1) : 0.5));
  const fixed = new Set(leaves);
  for (let pass = 0; pass < 200; ++pass)
    for (let i = 0; i < n; ++i)
      if (!fixed.has(i) && neighbours[i].length)
        x[i] = neighbours[i].reduce((sum, j) => sum + x[j], 0) / neighbours[i].length;
  return x;
}

function depthFirstOrder(neighbours) {
  const seen = new Array(neighbours.length).fill(false), order = [];
  for (let start = 0; start < neighbours.length; ++start) {
    const stack = [start];
    while (stack.length) {
      const i = stack.pop();
      if (seen[i]) continue;
      seen[i] = true;
      order.push(i);
      for (const j of [...neighbours[i]].reverse()) if (!seen[j]) stack.push(j);
    }
  }
  return order;
}
