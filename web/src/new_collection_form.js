// The form that creates a collection with its name and the settings chosen (admin key). A
// refusal (no key, the search key, a bad setting, a name in use) shows beside the button.
import { chosenSettings, settingFields } from "./collection_settings.js";
import { clearError, showError } from "./error_line.js";

export class NewCollectionForm {
  constructor({ api, form, onCreated }) {
    this.api = api;
    this.form = form;
    this.onCreated = onCreated;
    form.querySelector("#new-settings").append(...settingFields());
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      this.#create();
    });
  }

  async #create() {
    const error = this.form.querySelector("#create-error");
    clearError(error);
    const name = this.form.elements["new-name"].value.trim();
    if (!name) return showError(error, new Error("a collection needs a name"));
    const done = this.form.querySelector("#create-done");
    done.textContent = `creating ${name}…`;
    try {
      const created = await this.api.createCollection(name, chosenSettings(this.form));
      this.form.reset();
      done.textContent = `created ${created.name}`;
      await this.onCreated(created.name);
    } catch (failure) {
      done.textContent = "";
      showError(error, failure);
    }
  }
}
