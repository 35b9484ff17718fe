#ifndef spheroid_io_screen_log_h
#define spheroid_io_screen_log_h

#include <deal.II/base/mpi.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <streambuf>
#include <string>

namespace Spheroid
{
  namespace IO
  {
    /**
     * Copies what rank 0 prints on std::cout and std::cerr into a file
     * (the run's log.txt) for the lifetime of the object; the screen output
     * itself is unchanged.  The other ranks print nothing and write no file.
     * With @p append the file is continued (a resumed run), else begun anew.
     */
    class ScreenLog
    {
    public:
      ScreenLog(const std::string &filename,
                const MPI_Comm     mpi_communicator,
                const bool         append);
      ~ScreenLog();

      ScreenLog(const ScreenLog &) = delete;
      ScreenLog &
      operator=(const ScreenLog &) = delete;

    private:
      /// Writes each character to two stream buffers.
      class Tee : public std::streambuf
      {
      public:
        Tee(std::streambuf *screen, std::streambuf *file);

      protected:
        int
        overflow(int character) override;
        std::streamsize
        xsputn(const char *text, std::streamsize n) override;
        int
        sync() override;

      private:
        std::streambuf *screen;
        std::streambuf *file;
      };

      std::ofstream        file;
      std::unique_ptr<Tee> out_tee, error_tee;
      std::streambuf      *screen_out   = nullptr;
      std::streambuf      *screen_error = nullptr;
    };
  } // namespace IO
} // namespace Spheroid

#endif
