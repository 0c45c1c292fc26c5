// Formats a table of doubles as CSV rows with std::to_chars: the shortest text
// that reads back to the same double, at a speed that large runs need.
#include <charconv>
#include <string>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

namespace nb = nanobind;

namespace {

using Table = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;

nb::bytes format_csv_rows(Table table) {
  const size_t rows = table.shape(0);
  const size_t columns = table.shape(1);
  std::string text;
  {
    nb::gil_scoped_release release;
    text.reserve(rows * columns * 24);
    char cell[32];
    const double* value = table.data();
    for (size_t r = 0; r < rows; ++r) {
      for (size_t c = 0; c < columns; ++c, ++value) {
        if (c > 0) text.push_back(',');
        const auto end = std::to_chars(cell, cell + sizeof(cell), *value).ptr;
        text.append(cell, end);
      }
      text.push_back('\n');
    }
  }
  return nb::bytes(text.data(), text.size());
}

}  // namespace

void bind_csv_format(nb::module_& m) {
  m.def("format_csv_rows", &format_csv_rows, nb::arg("table"),
        "CSV rows of a (N, M) float64 table, shortest round-trip text, as bytes.");
}
