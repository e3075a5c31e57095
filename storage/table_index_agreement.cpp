#include "storage/table_index_agreement.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace reebdex {
namespace {

struct IndexColumns {
  std::string name;
  std::vector<std::string> columns;
};

// A SQL identifier quoted (index and column names come from the schema, not from users).
std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The indexes a digest can compare: every column a plain column of the table.
Result<std::vector<IndexColumns>> comparable_indexes(SqliteConnection& connection,
                                                     const std::string& table) {
  Result<SqliteStatement> list =
      connection.prepare("SELECT name, partial FROM pragma_index_list(?1)");
  if (!list) return list.error();
  list->bind_text(1, table);
  std::vector<IndexColumns> indexes;
  for (;;) {
    Result<bool> row = list->step();
    if (!row) return row.error();
    if (!*row) break;
    if (list->column_int64(1) != 0) continue;
    indexes.push_back({list->column_text(0), {}});
  }
  std::vector<IndexColumns> comparable;
  for (IndexColumns& index : indexes) {
    Result<SqliteStatement> info =
        connection.prepare("SELECT cid, name FROM pragma_index_info(?1) ORDER BY seqno");
    if (!info) return info.error();
    info->bind_text(1, index.name);
    bool plain = true;
    for (;;) {
      Result<bool> row = info->step();
      if (!row) return row.error();
      if (!*row) break;
      if (info->column_int64(0) < 0) plain = false;
      index.columns.push_back(info->column_text(1));
    }
    if (plain && !index.columns.empty()) comparable.push_back(std::move(index));
  }
  return comparable;
}

// FNV-1a over the values, then mixed with the rowid (splitmix64's finaliser): summed over rows,
// the same in any order.
std::uint64_t entry_digest(const SqliteStatement& row, std::size_t first, std::size_t count) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t c = first; c < first + count; ++c) {
    // The value's bytes as SQLite gives them (an integer as its text), read in place.
    const std::string_view value =
        row.column_is_null(int(c)) ? std::string_view("\x01null") : row.column_blob(int(c));
    for (unsigned char b : value) h = (h ^ b) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;
  }
  std::uint64_t z = h + std::uint64_t(row.column_int64(0)) * 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct Digest {
  std::uint64_t sum = 0;
  std::int64_t entries = 0;
  bool operator==(const Digest&) const = default;
};

// Reads `sql` (rowid first, then the columns of each index in turn) into one digest per index.
Result<std::vector<Digest>> digests(SqliteConnection& connection, const std::string& sql,
                                    const std::vector<std::size_t>& widths) {
  Result<SqliteStatement> scan = connection.prepare(sql);
  if (!scan) return scan.error();
  std::vector<Digest> out(widths.size());
  for (;;) {
    Result<bool> row = scan->step();
    if (!row) return row.error();
    if (!*row) break;
    std::size_t first = 1;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      out[i].sum += entry_digest(*scan, first, widths[i]);
      ++out[i].entries;
      first += widths[i];
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& columns) {
  std::string out;
  for (const std::string& c : columns) out += ", " + quoted(c);
  return out;
}

// The ids a stale unique index let in twice (a write checks uniqueness through the index), with
// their row ids, for the operator to choose from; "" for another table or none.
std::string twin_rows(SqliteConnection& connection, const std::string& table) {
  if (table != "models") return "";
  Result<SqliteStatement> twins = connection.prepare(
      "SELECT c.name || '/' || m.external_id || ' (rows ' || group_concat(m.id, ', ') || ')' "
      "FROM models AS m NOT INDEXED JOIN collections AS c ON c.id = m.collection_id "
      "GROUP BY m.collection_id, m.external_id HAVING count(*) > 1 LIMIT 5");
  std::string named;
  while (twins) {
    Result<bool> row = twins->step();
    if (!row || !*row) break;
    named += (named.empty() ? "" : ", ") + twins->column_text(0);
  }
  return named.empty() ? "" : "; more than one row of " + named;
}

}  // namespace

Result<std::string> indexes_out_of_step(SqliteConnection& connection, const std::string& table) {
  Result<std::vector<IndexColumns>> indexes = comparable_indexes(connection, table);
  if (!indexes) return indexes.error();
  if (indexes->empty()) return std::string();
  // One scan of the table's own b-tree for every index's columns.
  std::string through_table = "SELECT rowid";
  std::vector<std::size_t> widths;
  for (const IndexColumns& index : *indexes) {
    through_table += joined(index.columns);
    widths.push_back(index.columns.size());
  }
  through_table += " FROM " + quoted(table) + " NOT INDEXED";
  Result<std::vector<Digest>> rows = digests(connection, through_table, widths);
  if (!rows) return rows.error();
  for (std::size_t i = 0; i < indexes->size(); ++i) {
    const IndexColumns& index = (*indexes)[i];
    // Every column the index's own, and rowid in each entry: a scan of the index alone.
    const std::string through_index = "SELECT rowid" + joined(index.columns) + " FROM " +
                                      quoted(table) + " INDEXED BY " + quoted(index.name) +
                                      " ORDER BY" + joined(index.columns).substr(1);
    Result<std::vector<Digest>> entries = digests(connection, through_index, {widths[i]});
    if (!entries) return entries.error();
    if (entries->front() == (*rows)[i]) continue;
    return "index " + index.name + " of " + table + " is out of step with its table (" +
           std::to_string(entries->front().entries) + " entries, " +
           std::to_string((*rows)[i].entries) + " rows" +
           (entries->front().entries == (*rows)[i].entries ? ", not the same ones" : "") + ")";
  }
  return std::string();
}

Result<std::string> mend_out_of_step_indexes(SqliteConnection& connection, const std::string& path,
                                             bool writable) {
  std::string mended;
  for (const std::string table : {"collections", "models"}) {
    Result<std::string> why = indexes_out_of_step(connection, table);
    if (!why) return why.error();
    if (why->empty()) continue;
    if (!writable)
      return make_error("storage_corrupt",
                        path + ": " + *why +
                            "; a read-only opening does not mend it: open the file once with "
                            "'reebdex serve' or 'reebdex reindex' where it can be written, which "
                            "rebuilds the index from its table");
    Result<bool> rebuilt = connection.execute("REINDEX " + quoted(table));
    Result<std::string> after =
        rebuilt ? indexes_out_of_step(connection, table) : Result<std::string>(rebuilt.error());
    if (!after || !after->empty())
      return make_error("storage_corrupt",
                        path + ": " + *why + ", and rebuilding it failed (" +
                            (after ? *after : after.error().message) + ")" +
                            twin_rows(connection, table) +
                            "; nothing was changed: keep a copy of the file, then restore a "
                            "snapshot ('reebdex restore' keeps the file it replaces) or delete "
                            "the rows that should not be there");
    mended += (mended.empty() ? "" : "; ") + *why + ": rebuilt from the table";
  }
  return mended;
}

}  // namespace reebdex
