// A phase of a long request shown as words and a bar: "uploading 40 %", "analysing… 3 s".
// The element's data-phase names the phase and the bar's value is the fraction done (no value:
// a bar that only says "busy").
export class ProgressLine {
  constructor(element) {
    this.element = element;
    this.bar = element.querySelector("progress");
    this.text = element.querySelector(".progress-text");
  }

  set(phase, text, fraction = null) {
    this.element.hidden = false;
    this.element.dataset.phase = phase;
    this.text.textContent = text;
    if (fraction === null) this.bar.removeAttribute("value");
    else this.bar.value = Math.max(0, Math.min(1, fraction));
  }

  hide() {
    this.element.hidden = true;
    delete this.element.dataset.phase;
  }
}

export function percent(fraction) {
  return `${Math.round(100 * fraction)} %`;
}
