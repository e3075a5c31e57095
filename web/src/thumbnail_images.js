// The stored thumbnails of one list of models (search results, a page of the collection), each
// fetched with the key and shown through a blob URL. replace() starts a new list: the old URLs
// are revoked and the old fetches dropped, so pictures of another list never show up late.
export class ThumbnailImages {
  constructor(api) {
    this.api = api;
    this.urls = [];
    this.aborter = new AbortController();
  }

  replace() {
    this.aborter.abort();
    this.aborter = new AbortController();
    for (const url of this.urls) URL.revokeObjectURL(url);
    this.urls = [];
  }

  // Fills img with the model's thumbnail; img.dataset.state ends "loaded" or "missing" (with
  // the daemon's code in img.title). Resolves when settled; never rejects.
  async show(img, collection, id) {
    const { signal } = this.aborter;
    img.dataset.state = "loading";
    try {
      const blob = await this.api.thumbnail(collection, id, signal);
      if (signal.aborted) return;
      const url = URL.createObjectURL(blob);
      this.urls.push(url);
      await new Promise((resolve, reject) => {
        img.onload = resolve;
        img.onerror = () => reject(new Error("not a picture"));
        img.src = url;
      });
      img.dataset.state = "loaded";
    } catch (error) {
      if (signal.aborted) return;
      img.dataset.state = "missing";
      img.alt = "";  // a broken picture would show its alternative text over the frame
      img.title = `no thumbnail: ${error.message}`;
    }
  }
}

// An <img> for a model's stored thumbnail, to fill with show().
export function thumbnailImage(id, size = 96) {
  const img = document.createElement("img");
  img.className = "thumbnail";
  img.width = img.height = size;
  img.alt = `thumbnail of ${id}`;
  return img;
}
