// An error shown in the panel of the action that failed (not only in the header, which may be
// out of sight), with its code in data-code for whoever reads the page.
import { errorText } from "./api_error.js";

export function showError(element, error) {
  element.hidden = false;
  element.textContent = errorText(error);
  element.dataset.code = error?.code ?? "error";
}

export function clearError(element) {
  element.hidden = true;
  element.textContent = "";
  delete element.dataset.code;
}
