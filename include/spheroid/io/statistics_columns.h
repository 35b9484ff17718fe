#ifndef spheroid_io_statistics_columns_h
#define spheroid_io_statistics_columns_h

#include <string>
#include <vector>

namespace Spheroid
{
  namespace IO
  {
    /// What one column of statistics.csv holds.
    struct ColumnDescription
    {
      std::string name;
      /// SI unit, "1" for a pure number, "count" for a count.
      std::string unit;
      std::string meaning;
    };

    /// Every column that a model or the simulator may write, in the order
    /// of the documentation.
    const std::vector<ColumnDescription> &
    statistics_columns();

    /// The description of the column @p name; throws if it is not
    /// documented.
    const ColumnDescription &
    describe_column(const std::string &name);

    /// Markdown text that documents @p columns (the header of a
    /// statistics.csv, in its order) and the other files of a run's output
    /// directory.
    std::string
    output_documentation(const std::vector<std::string> &columns);
  } // namespace IO
} // namespace Spheroid

#endif
