#include "storage/page_filter_columns.h"

#include <algorithm>
#include <numeric>

namespace reebdex {
namespace {

// A payload member of the page, as the columns are built from it.
struct Member {
  std::string_view key, value;
  std::uint16_t slot = 0;
};

void add_text(std::string_view text, PageFilterColumns& out) {
  out.texts.append(text);
  out.text_ends.push_back(std::uint32_t(out.texts.size()));
}

// The distinct texts of `texts` (sorted) added to out's, and each one's code: its place among them.
std::vector<std::uint16_t> add_dictionary(std::span<const std::string_view> texts,
                                          PageFilterColumns& out) {
  std::vector<std::uint32_t> order(texts.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return texts[a] < texts[b]; });
  std::vector<std::uint16_t> codes(texts.size());
  std::uint16_t distinct = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || texts[order[i]] != texts[order[i - 1]]) {
      add_text(texts[order[i]], out);
      ++distinct;
    }
    codes[order[i]] = std::uint16_t(distinct - 1);
  }
  return codes;
}

// One key's members (in slot order): its text, values, entries and, unless every model has it,
// slots.
void add_key(std::span<const Member> members, std::size_t models, PageFilterColumns& out) {
  PageFilterKey key;
  key.text = std::uint32_t(out.text_ends.size());
  add_text(members.front().key, out);
  key.values = std::uint32_t(out.text_ends.size());
  std::vector<std::string_view> values;
  for (const Member& m : members) values.push_back(m.value);
  const std::vector<std::uint16_t> codes = add_dictionary(values, out);
  key.value_count = std::uint32_t(out.text_ends.size()) - key.values;
  key.codes = std::uint32_t(out.codes.size());
  key.entry_count = std::uint32_t(codes.size());
  out.codes.insert(out.codes.end(), codes.begin(), codes.end());
  key.slots = std::uint32_t(out.codes.size());
  if (members.size() < models)
    for (const Member& m : members) out.codes.push_back(m.slot);
  out.keys.push_back(key);
}

void add_payloads(std::span<const SharedPayload> payloads, PageFilterColumns& out) {
  std::vector<Member> members;
  for (std::size_t slot = 0; slot < payloads.size(); ++slot)
    if (payloads[slot])
      for (const auto& [key, value] : payloads[slot]->fields)
        members.push_back({key, value, std::uint16_t(slot)});
  // By key, then slot: each key's members together and in the page's order.
  std::sort(members.begin(), members.end(), [](const Member& a, const Member& b) {
    return a.key < b.key || (a.key == b.key && a.slot < b.slot);
  });
  for (std::size_t begin = 0, end = 0; begin < members.size(); begin = end) {
    end = begin + 1;
    while (end < members.size() && members[end].key == members[begin].key) ++end;
    add_key(std::span(members).subspan(begin, end - begin), payloads.size(), out);
  }
}

// The place of `text` among the sorted texts [first, first + count), or -1.
std::ptrdiff_t find_text(const PageFilterColumns& c, std::uint32_t first, std::uint32_t count,
                         std::string_view text) {
  std::uint32_t low = first, high = first + count;
  while (low < high) {
    const std::uint32_t mid = low + (high - low) / 2;
    if (c.text(mid) < text)
      low = mid + 1;
    else
      high = mid;
  }
  return low < first + count && c.text(low) == text ? std::ptrdiff_t(low - first) : -1;
}

const PageFilterKey* find_key(const PageFilterColumns& c, std::string_view text) {
  const auto at = std::lower_bound(
      c.keys.begin(), c.keys.end(), text,
      [&](const PageFilterKey& k, std::string_view t) { return c.text(k.text) < t; });
  return at != c.keys.end() && c.text(at->text) == text ? &*at : nullptr;
}

// The loops below the compiler vectorises (but for the scatter of a key only some models have):
// plain pointers and a count, since a store through uint8_t* could otherwise change a vector's
// own pointer for all it knows, and it would read that again at every step.

// admitted[i] |= (codes[i] == code).
void admit_equal(const std::uint16_t* codes, std::uint16_t code, std::uint8_t* admitted,
                 std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) admitted[i] |= std::uint8_t(codes[i] == code);
}

// admitted[i] &= (model i holds the value `code` of `key`).
void keep_holding(const PageFilterColumns& c, const PageFilterKey& key, std::uint16_t code,
                  std::uint8_t* admitted, std::size_t n) {
  const std::uint16_t* codes = c.codes.data() + key.codes;
  if (key.entry_count == n) {
    for (std::size_t i = 0; i < n; ++i) admitted[i] &= std::uint8_t(codes[i] == code);
    return;
  }
  std::vector<std::uint8_t> holds(n, 0);
  const std::uint16_t* slots = c.codes.data() + key.slots;
  for (std::size_t j = 0; j < key.entry_count; ++j)
    holds[slots[j]] = std::uint8_t(codes[j] == code);
  for (std::size_t i = 0; i < n; ++i) admitted[i] &= holds[i];
}

}  // namespace

PageFilterColumns page_filter_columns(std::span<const std::string> labels,
                                      std::span<const SharedPayload> payloads) {
  PageFilterColumns out;
  const std::vector<std::string_view> label_texts(labels.begin(), labels.end());
  out.codes = add_dictionary(label_texts, out);
  out.label_count = std::uint32_t(out.text_ends.size());
  add_payloads(payloads, out);
  return out;
}

void admit_page_models(const PageFilterColumns& c, const FilterTerms& terms,
                       std::span<std::uint8_t> admitted) {
  std::fill(admitted.begin(), admitted.end(), std::uint8_t(terms.labels.empty()));
  for (const std::string& wanted : terms.labels) {
    const std::ptrdiff_t code = find_text(c, 0, c.label_count, wanted);
    if (code >= 0)
      admit_equal(c.codes.data(), std::uint16_t(code), admitted.data(), admitted.size());
  }
  for (const auto& [key, value] : terms.filters) {
    const PageFilterKey* k = find_key(c, key);
    const std::ptrdiff_t code = k ? find_text(c, k->values, k->value_count, value) : -1;
    if (code < 0) return std::fill(admitted.begin(), admitted.end(), std::uint8_t(0));
    keep_holding(c, *k, std::uint16_t(code), admitted.data(), admitted.size());
  }
}

void prefetch_filter_columns(const PageFilterColumns& c) {
  __builtin_prefetch(c.codes.data());
  __builtin_prefetch(c.text_ends.data());
  __builtin_prefetch(c.texts.data());
  __builtin_prefetch(c.keys.data());
}

}  // namespace reebdex
