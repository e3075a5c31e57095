#include "storage/page_filter_columns.h"

#include <algorithm>
#include <numeric>

namespace reebdex {
namespace {

// A payload member of the page, as the columns are built from it.
struct Member {
  std::string_view key, value;
  PageText at;
};

std::string_view key_text(std::span<const SharedPayload> payloads, PageText t) {
  return payloads[t.slot]->fields[t.field].first;
}

std::string_view value_text(std::span<const SharedPayload> payloads, PageText t) {
  return payloads[t.slot]->fields[t.field].second;
}

// Where `text` is among `sorted` (texts as `text_of` reads them), or -1.
template <class T, class TextOf>
std::ptrdiff_t place_of(std::span<const T> sorted, std::string_view text, TextOf text_of) {
  const auto at = std::lower_bound(sorted.begin(), sorted.end(), text,
                                   [&](const T& t, std::string_view x) { return text_of(t) < x; });
  return at != sorted.end() && text_of(*at) == text ? at - sorted.begin() : -1;
}

void build_labels(std::span<const std::string> labels, PageFilterColumns& out) {
  std::vector<std::uint16_t> order(labels.size());
  std::iota(order.begin(), order.end(), std::uint16_t(0));
  std::sort(order.begin(), order.end(), [&](std::uint16_t a, std::uint16_t b) {
    return labels[a] < labels[b] || (labels[a] == labels[b] && a < b);
  });
  out.label_codes.resize(labels.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || labels[order[i]] != labels[order[i - 1]]) out.label_texts.push_back(order[i]);
    out.label_codes[order[i]] = std::uint16_t(out.label_texts.size() - 1);
  }
}

// One key's members (in slot order): its entries, and its values' dictionary.
void add_key(std::span<Member> members, std::size_t models, PageFilterColumns& out) {
  out.key_texts.push_back(members.front().at);
  std::vector<std::uint32_t> order(members.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return members[a].value < members[b].value; });
  std::vector<std::uint16_t> codes(members.size());
  const std::size_t first_value = out.value_texts.size();
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || members[order[i]].value != members[order[i - 1]].value)
      out.value_texts.push_back(members[order[i]].at);
    codes[order[i]] = std::uint16_t(out.value_texts.size() - 1 - first_value);
  }
  out.entry_codes.insert(out.entry_codes.end(), codes.begin(), codes.end());
  if (members.size() < models)  // a key every model has needs no slots: entry i is model i
    for (const Member& m : members) out.entry_slots.push_back(m.at.slot);
  out.key_entries.push_back(std::uint32_t(out.entry_codes.size()));
  out.key_slots.push_back(std::uint32_t(out.entry_slots.size()));
  out.key_values.push_back(std::uint32_t(out.value_texts.size()));
}

void build_payloads(std::span<const SharedPayload> payloads, PageFilterColumns& out) {
  std::vector<Member> members;
  for (std::size_t slot = 0; slot < payloads.size(); ++slot) {
    if (!payloads[slot]) continue;
    const auto& fields = payloads[slot]->fields;
    for (std::size_t f = 0; f < fields.size(); ++f)
      members.push_back(
          {fields[f].first, fields[f].second, {std::uint16_t(slot), std::uint16_t(f)}});
  }
  // By key, then slot: each key's members together and in the page's order.
  std::sort(members.begin(), members.end(), [](const Member& a, const Member& b) {
    return a.key < b.key || (a.key == b.key && a.at.slot < b.at.slot);
  });
  out.key_entries.assign(1, 0);
  out.key_slots.assign(1, 0);
  out.key_values.assign(1, 0);
  for (std::size_t begin = 0, end = 0; begin < members.size(); begin = end) {
    end = begin + 1;
    while (end < members.size() && members[end].key == members[begin].key) ++end;
    add_key(std::span(members).subspan(begin, end - begin), payloads.size(), out);
  }
}

// admitted[i] |= (codes[i] == code): a loop the compiler vectorises.
void admit_equal(std::span<const std::uint16_t> codes, std::uint16_t code,
                 std::span<std::uint8_t> admitted) {
  for (std::size_t i = 0; i < admitted.size(); ++i) admitted[i] |= std::uint8_t(codes[i] == code);
}

// admitted[i] &= (model i holds value `code` of key k).
void keep_holding(const PageFilterColumns& c, std::size_t k, std::uint16_t code,
                  std::span<std::uint8_t> admitted) {
  const std::span<const std::uint16_t> codes =
      std::span(c.entry_codes).subspan(c.key_entries[k], c.key_entries[k + 1] - c.key_entries[k]);
  if (codes.size() == admitted.size()) {
    for (std::size_t i = 0; i < admitted.size(); ++i) admitted[i] &= std::uint8_t(codes[i] == code);
    return;
  }
  std::vector<std::uint8_t> holds(admitted.size(), 0);
  const std::uint16_t* slots = c.entry_slots.data() + c.key_slots[k];
  for (std::size_t j = 0; j < codes.size(); ++j) holds[slots[j]] = std::uint8_t(codes[j] == code);
  for (std::size_t i = 0; i < admitted.size(); ++i) admitted[i] &= holds[i];
}

}  // namespace

PageFilterColumns page_filter_columns(std::span<const std::string> labels,
                                      std::span<const SharedPayload> payloads) {
  PageFilterColumns out;
  build_labels(labels, out);
  build_payloads(payloads, out);
  return out;
}

void admit_page_models(const PageFilterColumns& c, std::span<const std::string> labels,
                       std::span<const SharedPayload> payloads, const FilterTerms& terms,
                       std::span<std::uint8_t> admitted) {
  const auto none = [&] { std::fill(admitted.begin(), admitted.end(), std::uint8_t(0)); };
  std::fill(admitted.begin(), admitted.end(), std::uint8_t(terms.labels.empty()));
  for (const std::string& wanted : terms.labels) {
    const std::ptrdiff_t code =
        place_of(std::span(c.label_texts), wanted,
                 [&](std::uint16_t slot) -> std::string_view { return labels[slot]; });
    if (code >= 0) admit_equal(c.label_codes, std::uint16_t(code), admitted);
  }
  for (const auto& [key, value] : terms.filters) {
    const std::ptrdiff_t k =
        place_of(std::span(c.key_texts), key, [&](PageText t) { return key_text(payloads, t); });
    if (k < 0) return none();
    const std::span<const PageText> values =
        std::span(c.value_texts)
            .subspan(c.key_values[std::size_t(k)],
                     c.key_values[std::size_t(k) + 1] - c.key_values[std::size_t(k)]);
    const std::ptrdiff_t code =
        place_of(values, value, [&](PageText t) { return value_text(payloads, t); });
    if (code < 0) return none();
    keep_holding(c, std::size_t(k), std::uint16_t(code), admitted);
  }
}

}  // namespace reebdex
