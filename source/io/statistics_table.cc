#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <spheroid/io/statistics_columns.h>
#include <spheroid/io/statistics_table.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace Spheroid
{
  namespace IO
  {
    StatisticsTable::StatisticsTable(const std::string &filename,
                                     const MPI_Comm     mpi_communicator)
      : filename(filename)
      , mpi_communicator(mpi_communicator)
    {}



    void
    StatisticsTable::add_value(const std::string &column, const double value)
    {
      for (auto &entry : current_row)
        if (entry.first == column)
          {
            entry.second = value;
            return;
          }
      current_row.emplace_back(column, value);
    }



    void
    StatisticsTable::finish_row()
    {
      for (const auto &[column, value] : current_row)
        AssertThrow(std::isfinite(value),
                    dealii::ExcMessage("The statistics column '" + column +
                                       "' is not a finite number; the row is "
                                       "not written."));
      const unsigned int n_known_columns = columns.size();
      for (const auto &entry : current_row)
        if (std::find(columns.begin(), columns.end(), entry.first) ==
            columns.end())
          columns.push_back(entry.first);
      if (columns.size() != n_known_columns)
        write_documentation();

      std::vector<double> row(columns.size(),
                              std::numeric_limits<double>::quiet_NaN());
      for (const auto &[column, value] : current_row)
        row[std::find(columns.begin(), columns.end(), column) -
            columns.begin()] = value;
      rows.push_back(row);
      current_row.clear();
      // A new column changes the width of every earlier row.
      if (columns.size() != n_known_columns)
        format_rows();
      else
        formatted_rows += formatted_row(rows.back());
      write();
    }



    void
    StatisticsTable::restore(const std::vector<std::string>         &names,
                             const std::vector<std::vector<double>> &values)
    {
      columns = names;
      rows    = values;
      current_row.clear();
      format_rows();
      write_documentation();
      write();
    }



    void
    StatisticsTable::write_documentation() const
    {
      if (dealii::Utilities::MPI::this_mpi_process(mpi_communicator) != 0)
        return;
      const std::string name =
        std::filesystem::path(filename).replace_extension(".md").string();
      const std::string temporary = name + ".tmp";
      {
        std::ofstream out(temporary);
        AssertThrow(out,
                    dealii::ExcMessage("Cannot write the file " + temporary +
                                       "."));
        out << output_documentation(columns);
      }
      AssertThrow(std::rename(temporary.c_str(), name.c_str()) == 0,
                  dealii::ExcMessage("Cannot write the file " + name + "."));
    }



    double
    StatisticsTable::last_value(const std::string &column) const
    {
      const auto it = std::find(columns.begin(), columns.end(), column);
      Assert(it != columns.end() && !rows.empty(),
             dealii::ExcMessage("No statistics column " + column));
      return rows.back()[it - columns.begin()];
    }



    std::string
    StatisticsTable::formatted_row(const std::vector<double> &row) const
    {
      std::ostringstream out;
      out << std::setprecision(12);
      for (unsigned int c = 0; c < columns.size(); ++c)
        {
          if (c)
            out << ',';
          // A column that only later rows have stays empty before.
          if (c < row.size() && !std::isnan(row[c]))
            out << row[c];
        }
      out << '\n';
      return out.str();
    }



    void
    StatisticsTable::format_rows()
    {
      formatted_rows.clear();
      for (const auto &row : rows)
        formatted_rows += formatted_row(row);
    }



    void
    StatisticsTable::write() const
    {
      if (dealii::Utilities::MPI::this_mpi_process(mpi_communicator) != 0)
        return;
      const std::string temporary = filename + ".tmp";
      {
        std::ofstream out(temporary);
        AssertThrow(out,
                    dealii::ExcMessage("Cannot write the statistics file " +
                                       temporary + "."));
        for (unsigned int c = 0; c < columns.size(); ++c)
          out << (c ? "," : "") << columns[c];
        out << '\n' << formatted_rows;
      }
      AssertThrow(std::rename(temporary.c_str(), filename.c_str()) == 0,
                  dealii::ExcMessage("Cannot write the statistics file " +
                                     filename + "."));
    }



    const std::vector<double> &
    StatisticsData::column(const std::string &name) const
    {
      const auto it = std::find(names.begin(), names.end(), name);
      AssertThrow(it != names.end(),
                  dealii::ExcMessage("The statistics have no column '" + name +
                                     "'."));
      return columns[it - names.begin()];
    }



    StatisticsData
    read_statistics(const std::string &filename)
    {
      std::ifstream in(filename);
      AssertThrow(in, dealii::ExcMessage("Cannot open " + filename + "."));
      StatisticsData data;
      std::string    line;
      std::getline(in, line);
      data.names = dealii::Utilities::split_string_list(line, ',');
      data.columns.resize(data.names.size());
      for (unsigned int line_number = 2; std::getline(in, line); ++line_number)
        {
          const std::vector<std::string> fields =
            dealii::Utilities::split_string_list(line, ',');
          AssertThrow(fields.size() == data.names.size(),
                      dealii::ExcMessage(filename + ", line " +
                                         std::to_string(line_number) +
                                         ": wrong number of values."));
          for (unsigned int c = 0; c < fields.size(); ++c)
            data.columns[c].push_back(
              fields[c].empty() ?
                std::numeric_limits<double>::quiet_NaN() :
                dealii::Utilities::string_to_double(fields[c]));
        }
      return data;
    }
  } // namespace IO
} // namespace Spheroid
