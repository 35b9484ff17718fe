#include <deal.II/base/exceptions.h>

#include <spheroid/io/screen_log.h>

namespace Spheroid
{
  namespace IO
  {
    ScreenLog::Tee::Tee(std::streambuf *screen, std::streambuf *file)
      : screen(screen)
      , file(file)
    {}



    int
    ScreenLog::Tee::overflow(const int character)
    {
      if (character == traits_type::eof())
        return traits_type::not_eof(character);
      const char c = traits_type::to_char_type(character);
      file->sputc(c);
      return screen->sputc(c);
    }



    std::streamsize
    ScreenLog::Tee::xsputn(const char *text, const std::streamsize n)
    {
      file->sputn(text, n);
      return screen->sputn(text, n);
    }



    int
    ScreenLog::Tee::sync()
    {
      // The log is flushed with the screen, so that a killed run's log.txt
      // ends where its screen output did.
      file->pubsync();
      return screen->pubsync();
    }



    ScreenLog::ScreenLog(const std::string &filename,
                         const MPI_Comm     mpi_communicator,
                         const bool         append)
    {
      if (dealii::Utilities::MPI::this_mpi_process(mpi_communicator) != 0)
        return;
      file.open(filename, append ? std::ios::app : std::ios::trunc);
      AssertThrow(file,
                  dealii::ExcMessage("Cannot write the log file " + filename +
                                     "."));
      screen_out   = std::cout.rdbuf();
      screen_error = std::cerr.rdbuf();
      out_tee      = std::make_unique<Tee>(screen_out, file.rdbuf());
      error_tee    = std::make_unique<Tee>(screen_error, file.rdbuf());
      std::cout.rdbuf(out_tee.get());
      std::cerr.rdbuf(error_tee.get());
    }



    ScreenLog::~ScreenLog()
    {
      if (!out_tee)
        return;
      std::cout.flush();
      std::cerr.flush();
      std::cout.rdbuf(screen_out);
      std::cerr.rdbuf(screen_error);
    }
  } // namespace IO
} // namespace Spheroid
