"""clients/python/reebdex_client.py against the real daemon: `reebdex serve` on a free loopback
port, with an admin and a search key, over a temporary index filled with TOSCA meshes through
the client itself. Every method of the client is called and its answer checked.

    python3 tests/clients/python/test_reebdex_client.py [--binary PATH] [--shared DIR] [-v]

The binary is --binary, else REEBDEX_BINARY, else build/reebdex; the data folder --shared, else
REEBDEX_SHARED_DIR, else ../shared beside the repository. REEBDEX_DAEMON_LOG=1 shows the daemon's
log.
"""

import argparse
import csv
import http.server
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import unittest

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", ".."))
sys.path.insert(0, os.path.join(REPO, "clients", "python"))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree

from reebdex_client import Client, ReebdexError  # noqa: E402

BINARY = os.environ.get("REEBDEX_BINARY", os.path.join(REPO, "build", "reebdex"))
SHARED = os.environ.get("REEBDEX_SHARED_DIR", os.path.join(REPO, "..", "shared"))
ADMIN_KEY, SEARCH_KEY = "admin-key-for-the-client-test", "search-key-for-the-client-test"
# The collection every read test uses: three cats and six others, imported at the start.
INDEXED = ["cat0", "cat1", "cat2", "dog0", "dog1", "horse0", "horse5", "wolf0", "centaur0"]

daemon = None  # the Daemon of this run, started by setUpModule


def mesh(name):
    """The path of a TOSCA mesh."""
    return os.path.join(SHARED, "datasets", "tosca5k", "meshes", name + ".off")


def tosca_label(name):
    """The class of a TOSCA mesh in labels.csv."""
    if not hasattr(tosca_label, "table"):
        with open(os.path.join(SHARED, "datasets", "tosca5k", "labels.csv")) as f:
            tosca_label.table = {row["file"]: row["class"] for row in csv.DictReader(f)}
    return tosca_label.table[name + ".off"]


class Daemon:
    """`reebdex serve` over an index in a temporary folder, on the port it picks."""

    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="reebdex-python-client-")
        env = dict(os.environ, REEBDEX_ADMIN_KEY=ADMIN_KEY, REEBDEX_SEARCH_KEY=SEARCH_KEY)
        log = None if os.environ.get("REEBDEX_DAEMON_LOG") else subprocess.DEVNULL
        try:
            self.process = subprocess.Popen(
                [BINARY, "serve", "--db", os.path.join(self.dir, "index.db"),
                 "--listen", "127.0.0.1:0"],
                env=env, stdout=subprocess.PIPE, stderr=log, text=True)
        except OSError:
            shutil.rmtree(self.dir, ignore_errors=True)
            raise
        self.url = self._listening_url()

    def _listening_url(self):
        """Reads stdout until "listening on HOST:PORT" (within 30 s)."""
        found = {}

        def read():
            for line in self.process.stdout:
                m = re.search(r"listening on (\S+:\d+)", line)
                if m:
                    found["url"] = "http://" + m.group(1)
                    return

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        reader.join(30)
        if "url" not in found:
            self.stop()
            raise RuntimeError(f"{BINARY} serve did not say where it listens")
        return found["url"]

    def client(self, key=None):
        return Client(self.url, key=key, timeout=60)

    def stop(self):
        """SIGTERM, and the daemon's exit status."""
        self.process.send_signal(signal.SIGTERM)
        status = self.process.wait(30)
        shutil.rmtree(self.dir, ignore_errors=True)
        return status


def setUpModule():
    global daemon
    daemon = Daemon()
    unittest.addModuleCleanup(stop_daemon)  # run even when the rest of this fails
    admin = daemon.client(ADMIN_KEY)
    admin.create_collection("tosca")
    task = admin.import_meshes("tosca", [mesh(n) for n in INDEXED],
                               labels=[tosca_label(n) for n in INDEXED])
    final = admin.wait_for_task(task, timeout=120)
    if (final["state"], final["done"], final["failed"]) != ("done", len(INDEXED), 0):
        raise RuntimeError(f"the import of the test collection failed: {final}")


def stop_daemon():
    status = daemon.stop()
    if status != 0:
        raise RuntimeError(f"reebdex serve exited with {status} on SIGTERM")


class Case(unittest.TestCase):
    """Clients with each kind of key, and a check of raised errors."""

    def setUp(self):
        self.admin = daemon.client(ADMIN_KEY)
        self.search_client = daemon.client(SEARCH_KEY)

    def assertRaisesCode(self, status, code, call, *args, **kwargs):
        """`call` raises ReebdexError with this status and code; returns the error."""
        with self.assertRaises(ReebdexError) as caught:
            call(*args, **kwargs)
        self.assertEqual((caught.exception.status, caught.exception.code), (status, code),
                         caught.exception.message)
        self.assertTrue(caught.exception.message)
        return caught.exception


class ServiceTest(Case):
    def test_health_needs_no_key(self):
        self.assertEqual(daemon.client().health(), {"status": "ok"})

    def test_ready_counts_the_index(self):
        ready = daemon.client().ready()
        self.assertEqual(ready["status"], "ready")
        self.assertGreaterEqual(ready["models"], len(INDEXED))
        self.assertGreaterEqual(ready["collections"], 1)

    def test_metrics_are_prometheus_text(self):
        text = self.search_client.metrics()
        self.assertIn("reebdex_requests_total", text)
        self.assertRegex(text, r'reebdex_models\{collection="tosca"\} ')

    def test_snapshot_is_an_sqlite_file(self):
        path = os.path.join(daemon.dir, "copy.sqlite3")
        size = self.admin.save_snapshot(path)
        with open(path, "rb") as f:
            self.assertEqual(f.read(16), b"SQLite format 3\x00")
        self.assertEqual(os.path.getsize(path), size)


class CollectionTest(Case):
    def test_create_read_change_delete(self):
        made = self.admin.create_collection("coarse", {"persistence": 0.15})
        self.assertEqual((made["name"], made["models"]), ("coarse", 0))
        self.assertEqual(made["settings"]["persistence"], 0.15)
        self.assertEqual(made["settings"]["chart_metric"], "log")  # the default, written down
        self.assertIn("coarse", [c["name"] for c in self.search_client.collections()])
        self.admin.add_model("coarse", mesh("cat0"), label="cat")
        read = self.search_client.collection("coarse")
        self.assertEqual(read["models"], 1)
        self.assertGreater(read["charts"], 0)
        self.assertEqual(read["charts"], read["disks"] + read["annuli"])
        self.assertEqual(read["damaged_models"], 0)
        changed = self.admin.update_settings("coarse", {"persistence": 0.1})
        self.assertEqual(changed["settings"]["persistence"], 0.1)
        self.assertEqual(changed["reindex"]["changed_settings"], ["persistence"])
        self.assertEqual(changed["reindex"]["models"], 1)
        self.assertIsNone(self.admin.delete_collection("coarse"))
        self.assertRaisesCode(404, "collection_not_found", self.search_client.collection, "coarse")
        self.assertNotIn("coarse", [c["name"] for c in self.search_client.collections()])

    def test_refusals(self):
        self.assertRaisesCode(409, "collection_exists", self.admin.create_collection, "tosca")
        self.assertRaisesCode(400, "invalid_setting", self.admin.create_collection, "bad",
                              {"persistence": 2})
        self.assertRaisesCode(400, "invalid_setting", self.admin.update_settings, "tosca",
                              {"no_such_setting": 1})
        self.assertRaisesCode(400, "invalid_name", self.admin.create_collection, "..")
        self.assertRaisesCode(404, "collection_not_found", self.admin.delete_collection, "nope")
        self.assertRaisesCode(404, "collection_not_found", self.admin.update_settings, "nope",
                              {"persistence": 0.1})


class ModelTest(Case):
    @classmethod
    def setUpClass(cls):
        daemon.client(ADMIN_KEY).create_collection("models")

    def test_add_read_replace_delete(self):
        added = self.admin.add_model("models", mesh("cat0"), id="first", label="cat",
                                     signatures=True)
        self.assertEqual((added["id"], added["label"], added["format"]), ("first", "cat", "off"))
        self.assertGreater(added["chart_count"], 0)
        self.assertEqual(len(added["charts"]), added["chart_count"])
        self.assertEqual(len(added["charts"][0]["signature"]), 64)
        self.assertIn("total", added["timings_ms"])
        self.assertRaisesCode(409, "model_exists", self.admin.add_model, "models", mesh("cat1"),
                              id="first")
        read = self.search_client.model("models", "first")
        self.assertEqual((read["label"], read["vertices"]), ("cat", added["vertices"]))
        self.assertEqual(len(read["charts"]), added["chart_count"])
        replaced = self.admin.put_model("models", "first", mesh("dog0"), label="dog")
        self.assertEqual((replaced["id"], replaced["label"]), ("first", "dog"))
        self.assertNotEqual(replaced["content_hash"], added["content_hash"])
        self.assertEqual(self.search_client.model("models", "first")["label"], "dog")
        with open(mesh("dog0"), "rb") as f:
            self.assertEqual(self.search_client.mesh("models", "first"), f.read())
        self.assertIsNone(self.admin.delete_model("models", "first"))
        self.assertRaisesCode(404, "model_not_found", self.search_client.model, "models", "first")
        self.assertRaisesCode(404, "model_not_found", self.admin.delete_model, "models", "first")

    def test_ids_come_from_the_file_name_or_the_content(self):
        self.assertEqual(self.admin.add_model("models", mesh("wolf1"))["id"], "wolf1")
        with open(mesh("wolf2"), "rb") as f:
            data = f.read()
        by_bytes = self.admin.add_model("models", data, format="off")
        self.assertEqual(by_bytes["id"], by_bytes["content_hash"][:16])
        made = self.admin.put_model("models", "named", data)  # PUT creates too
        self.assertEqual((made["id"], made["label"]), ("named", ""))

    def test_refused_meshes(self):
        self.assertRaisesCode(415, "mesh_format_unknown", self.admin.add_model, "models",
                              b"hello world")
        self.assertRaisesCode(400, "mesh_parse_error", self.admin.add_model, "models",
                              b"OFF garbage", format="off")
        self.assertRaisesCode(404, "collection_not_found", self.admin.add_model, "nope",
                              mesh("cat0"))
        self.assertRaisesCode(400, "invalid_path", self.admin.model, "models", "a/b")

    def test_pages(self):
        first = self.search_client.models("tosca", offset=0, limit=4)
        self.assertEqual((first["offset"], first["limit"], first["total"]), (0, 4, len(INDEXED)))
        self.assertEqual(len(first["results"]), 4)
        rest = self.search_client.models("tosca", offset=4, limit=100)
        ids = [m["id"] for m in first["results"] + rest["results"]]
        self.assertEqual(sorted(ids), sorted(INDEXED))
        summary = first["results"][0]
        self.assertEqual(summary["label"], tosca_label(summary["id"]))
        self.assertEqual(len(summary["content_hash"]), 64)
        self.assertEqual([m["id"] for m in self.search_client.iter_models("tosca", page=2)], ids)
        self.assertRaisesCode(400, "invalid_parameter", self.search_client.models, "tosca",
                              limit=0)

    def test_charts_view(self):
        view = self.search_client.charts("tosca", "cat0")
        self.assertEqual((view["id"], view["label"]), ("cat0", "cat"))
        geometry = view["geometry"]
        self.assertEqual(len(geometry["face_charts"]) * 3, len(geometry["triangles"]))
        stored = self.search_client.model("tosca", "cat0")
        self.assertEqual(len(view["charts"]), stored["chart_count"])


class SearchTest(Case):
    def test_a_cat_finds_cats(self):
        answer = self.search_client.search("tosca", mesh("cat3"), k=3)
        self.assertEqual(answer["collection"], "tosca")
        results = answer["results"]
        self.assertEqual([r["label"] for r in results], ["cat"] * 3)
        distances = [r["distance"] for r in results]
        self.assertEqual(distances, sorted(distances))
        self.assertTrue(all(r["rcu"] > 0 and r["spectral"] > 0 for r in results))
        self.assertTrue(results[0]["matches"])
        self.assertEqual(answer["query"]["format"], "off")
        self.assertIn("analysis", answer["timings_ms"])

    def test_a_horse_by_bytes_finds_a_horse(self):
        with open(mesh("horse6"), "rb") as f:
            answer = self.search_client.search("tosca", f.read(), k=1, format="off")
        self.assertEqual([r["label"] for r in answer["results"]], ["horse"])

    def test_k_and_geometry(self):
        answer = self.search_client.search("tosca", mesh("dog2"), k=len(INDEXED) + 5,
                                           geometry=True)
        self.assertEqual(len(answer["results"]), len(INDEXED))
        self.assertEqual(answer["results"][0]["label"], "dog")
        self.assertEqual(len(answer["query"]["geometry"]["positions"]),
                         3 * answer["query"]["vertices"])
        self.assertNotIn("geometry", self.search_client.search("tosca", mesh("dog2"), k=1)["query"])
        self.assertRaisesCode(400, "invalid_parameter", self.search_client.search, "tosca",
                              mesh("dog2"), k=0)

    def test_similar_leaves_the_model_out(self):
        answer = self.search_client.similar("tosca", "cat0", k=2)
        self.assertEqual((answer["query"]["id"], answer["query"]["label"]), ("cat0", "cat"))
        self.assertEqual([r["label"] for r in answer["results"]], ["cat", "cat"])
        self.assertNotIn("cat0", [r["id"] for r in answer["results"]])
        self.assertRaisesCode(404, "model_not_found", self.search_client.similar, "tosca", "nope")

    def test_signatures(self):
        analysis = self.search_client.signatures(mesh("cat3"))
        self.assertEqual(analysis["format"], "off")
        self.assertEqual(len(analysis["spectrum"]), 20)
        self.assertTrue(all(len(c["signature"]) == 64 for c in analysis["charts"]))
        self.assertIn("geometry", self.search_client.signatures(mesh("cat3"), geometry=True))


class ImportTest(Case):
    def test_the_imported_models_are_there(self):
        self.assertEqual(self.search_client.model("tosca", "horse5")["label"], "horse")

    def test_failures_are_reported_and_the_rest_stored(self):
        self.admin.create_collection("imports")
        task = self.admin.import_meshes("imports", [mesh("cat4"), ("junk.off", b"OFF garbage")],
                                        ids=["kitten", "junk"])
        self.assertEqual((task["state"], task["total"], task["collection"]),
                         ("running", 2, "imports"))
        final = self.admin.wait_for_task(task["id"], timeout=60)
        self.assertEqual((final["state"], final["done"], final["failed"]), ("done", 1, 1))
        self.assertEqual([(f["id"], f["code"]) for f in final["failures"]],
                         [("junk", "mesh_parse_error")])
        self.assertEqual(self.search_client.model("imports", "kitten")["label"], "")
        self.assertEqual(self.search_client.task(task["id"]), final)
        self.assertIn(final, self.search_client.tasks())
        self.assertEqual(self.admin.cancel_task(task["id"])["state"], "done")  # had ended

    def test_cancel(self):
        self.admin.create_collection("cancelled")
        names = ["cat5", "cat6", "cat7", "cat8"]
        task = self.admin.import_meshes("cancelled", [mesh(n) for n in names])
        final = self.admin.cancel_task(task["id"])
        self.assertIn(final["state"], ("cancelled", "done"))
        self.assertEqual(self.search_client.task(task["id"])["state"], final["state"])
        stored = self.search_client.models("cancelled")["total"]
        self.assertEqual(stored, final["done"])
        if final["state"] == "cancelled":
            self.assertLess(final["done"], len(names))

    def test_a_report_of_another_task_is_not_followed(self):
        self.admin.create_collection("followed")
        task = self.admin.import_meshes("followed", [mesh("cat5")])
        # As if the daemon had given this id to another collection's import.
        other = dict(task, collection="tosca")
        self.assertRaisesCode(200, "task_mismatch", self.admin.wait_for_task, other, timeout=60)
        self.assertEqual(self.admin.wait_for_task(task, timeout=60)["done"], 1)
        self.assertRegex(task["id"], r"^import-[0-9a-f]{16}$")

    def test_refusals(self):
        self.assertRaisesCode(400, "invalid_parameter", self.admin.import_meshes, "tosca",
                              [mesh("cat9")], labels=["cat", "dog"])
        self.assertRaisesCode(400, "mesh_missing", self.admin.import_meshes, "tosca", [],
                              labels=[])
        self.assertRaisesCode(404, "collection_not_found", self.admin.import_meshes, "nope",
                              [mesh("cat9")])
        self.assertRaisesCode(404, "task_not_found", self.search_client.task, "nope")
        self.assertRaisesCode(404, "task_not_found", self.admin.cancel_task, "nope")
        self.assertRaisesCode(403, "forbidden", self.search_client.cancel_task, "nope")


class AliasTest(Case):
    def test_make_use_repoint_delete(self):
        self.admin.create_collection("aliased")
        self.admin.add_model("aliased", mesh("horse7"), label="horse")
        self.assertEqual(self.admin.put_alias("shapes", "tosca"),
                         {"name": "shapes", "collection": "tosca"})
        self.assertEqual(self.search_client.alias("shapes")["collection"], "tosca")
        self.assertIn({"name": "shapes", "collection": "tosca"}, self.search_client.aliases())
        answer = self.search_client.search("shapes", mesh("cat3"), k=1)
        self.assertEqual((answer["collection"], answer["results"][0]["label"]), ("tosca", "cat"))
        self.admin.put_alias("shapes", "aliased")  # repointed
        answer = self.search_client.search("shapes", mesh("cat3"), k=5)
        self.assertEqual(answer["collection"], "aliased")
        self.assertEqual([r["id"] for r in answer["results"]], ["horse7"])
        self.assertRaisesCode(409, "collection_aliased", self.admin.delete_collection, "aliased")
        self.assertRaisesCode(409, "name_in_use", self.admin.put_alias, "tosca", "aliased")
        self.assertIsNone(self.admin.delete_alias("shapes"))
        self.assertRaisesCode(404, "alias_not_found", self.search_client.alias, "shapes")
        self.assertRaisesCode(404, "collection_not_found", self.admin.put_alias, "x", "nope")
        self.admin.delete_collection("aliased")


class AccessTest(Case):
    def test_keys(self):
        self.assertRaisesCode(401, "unauthorized", daemon.client().collections)
        self.assertRaisesCode(403, "forbidden", daemon.client("wrong").collections)
        self.assertRaisesCode(403, "forbidden", self.search_client.create_collection, "x")
        self.assertRaisesCode(403, "forbidden", self.search_client.add_model, "tosca",
                              mesh("cat0"))
        self.assertEqual(daemon.client("wrong").health()["status"], "ok")

    def test_an_unknown_collection(self):
        error = self.assertRaisesCode(404, "collection_not_found", self.search_client.search,
                                      "nope", mesh("cat0"))
        self.assertIn("nope", error.message)
        self.assertIn("collection_not_found", str(error))

    def test_an_unknown_route(self):
        self.assertRaisesCode(404, "not_found", self.search_client.request, "GET", "/v1/nothing")

    def test_an_answer_that_is_not_the_daemons(self):
        class Proxy(http.server.BaseHTTPRequestHandler):
            def do_GET(self):
                self.send_response(502)
                self.send_header("Content-Type", "text/html")
                self.end_headers()
                self.wfile.write(b"<h1>Bad Gateway</h1>")

            def log_message(self, *args):
                pass

        server = http.server.HTTPServer(("127.0.0.1", 0), Proxy)
        threading.Thread(target=server.serve_forever, daemon=True).start()
        try:
            client = Client(f"127.0.0.1:{server.server_port}")
            error = self.assertRaisesCode(502, "http_error", client.health)
            self.assertIn("Bad Gateway", error.message)
        finally:
            server.shutdown()
            server.server_close()


class SearchScopeTest(Case):
    """Search offset, labels and filters, payloads, thumbnails and the served OpenAPI."""

    def test_offset_pages_through_the_ranking(self):
        whole = self.search_client.search("tosca", mesh("cat3"), k=4)["results"]
        page = self.search_client.search("tosca", mesh("cat3"), k=2, offset=2)["results"]
        self.assertEqual([r["id"] for r in page], [r["id"] for r in whole[2:4]])

    def test_labels_keep_those_labels(self):
        answer = self.search_client.search("tosca", mesh("dog2"), k=10, labels=["cat", "wolf"])
        self.assertEqual(sorted(r["id"] for r in answer["results"]), ["cat0", "cat1", "cat2",
                                                                        "wolf0"])
        similar = self.search_client.similar("tosca", "cat0", k=10, labels=["horse"])
        self.assertEqual(sorted(r["id"] for r in similar["results"]), ["horse0", "horse5"])

    def test_payloads_and_filters(self):
        self.admin.create_collection("payloads")
        self.admin.add_model("payloads", mesh("cat0"), label="cat",
                             payload={"shop": "north", "price": 3})
        self.admin.put_model("payloads", "dog", mesh("dog0"), payload={"shop": "south"})
        self.assertEqual(self.search_client.model("payloads", "cat0")["payload"],
                         {"shop": "north", "price": 3})
        self.admin.set_payload("payloads", "cat0", {"shop": "south", "price": 4})
        self.assertEqual(self.search_client.model("payloads", "cat0")["payload"],
                         {"shop": "south", "price": 4})
        results = self.search_client.search("payloads", mesh("cat3"), k=5,
                                            filters={"shop": "south"})["results"]
        self.assertEqual([r["id"] for r in results], ["cat0", "dog"])
        self.assertEqual(results[0]["payload"], {"shop": "south", "price": 4})
        only = self.search_client.search("payloads", mesh("cat3"), filters={"price": 4})
        self.assertEqual([r["id"] for r in only["results"]], ["cat0"])
        none = self.search_client.search("payloads", mesh("cat3"), filters=[("shop", "west")])
        self.assertEqual(none["results"], [])

    def test_thumbnail_is_a_png(self):
        png = self.search_client.thumbnail("tosca", "cat0")
        self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
        self.assertEqual(png[12:24], b"IHDR" + (128).to_bytes(4, "big") * 2)  # 128 x 128
        self.assertRaisesCode(404, "model_not_found", self.search_client.thumbnail, "tosca", "x")

    def test_openapi_is_served(self):
        document = self.search_client.openapi("json")
        self.assertTrue(document["openapi"].startswith("3."))
        self.assertIn("/v1/collections/{collection}/search", document["paths"])
        self.assertTrue(self.search_client.openapi("yaml").startswith("openapi:"))


def main():
    global BINARY, SHARED
    parser = argparse.ArgumentParser(add_help=False)
    parser.add_argument("--binary", default=BINARY)
    parser.add_argument("--shared", default=SHARED)
    known, rest = parser.parse_known_args()
    BINARY, SHARED = os.path.abspath(known.binary), os.path.abspath(known.shared)
    unittest.main(argv=[sys.argv[0]] + rest)


if __name__ == "__main__":
    main()
