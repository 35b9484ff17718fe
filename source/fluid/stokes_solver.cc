#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <spheroid/core/solve_failure.h>
#include <spheroid/fluid/stokes_solver.h>

#include <cmath>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// The blocks of the system (see StokesSolver::reinit()).
      constexpr unsigned int velocity_block_index = 0;
      constexpr unsigned int pressure_block_index = 1;

      /// The scaled system and the scaled preconditioner as the two
      /// operators the Krylov method asks for.
      struct ScaledSystem
      {
        const StokesSolver &solver;
        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const
        {
          solver.vmult(dst, src);
        }
      };

      struct ScaledPreconditioner
      {
        const StokesSolver &solver;
        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const
        {
          solver.precondition(dst, src);
        }
      };

      /// dst_i = a_i b_i on the local entries.
      void
      scale(TrilinosWrappers::MPI::Vector       &dst,
            const TrilinosWrappers::MPI::Vector &a,
            const TrilinosWrappers::MPI::Vector &b)
      {
        double       *d = dst.begin();
        const double *x = a.begin();
        const double *y = b.begin();
        for (unsigned int i = 0; i < dst.locally_owned_size(); ++i)
          d[i] = x[i] * y[i];
      }

      /// One locally owned row of a matrix, in global indices.
      struct MatrixRow
      {
        types::global_dof_index              index = 0;
        std::vector<types::global_dof_index> columns;
        std::vector<double>                  values;
      };

      /// Reads the row of local index @p local_row of the full system split
      /// into its velocity and its pressure columns, in block numbering;
      /// returns the row's block.
      unsigned int
      read_split_row(const Epetra_CrsMatrix &matrix,
                     const int               local_row,
                     const BlockNumbering   &blocks,
                     MatrixRow              &velocity_part,
                     MatrixRow              &pressure_part)
      {
        int     n_entries;
        double *values;
        int    *local_columns;
        matrix.ExtractMyRowView(local_row, n_entries, values, local_columns);
        const types::global_dof_index row =
          TrilinosWrappers::global_index(matrix.RowMap(), local_row);
        velocity_part.index = pressure_part.index = blocks.index_in_block(row);
        for (MatrixRow *part : {&velocity_part, &pressure_part})
          {
            part->columns.clear();
            part->values.clear();
          }
        for (int k = 0; k < n_entries; ++k)
          {
            const types::global_dof_index column =
              TrilinosWrappers::global_index(matrix.ColMap(), local_columns[k]);
            MatrixRow &part =
              (blocks.block_of(column) == velocity_block_index ? velocity_part :
                                                                 pressure_part);
            part.columns.push_back(blocks.index_in_block(column));
            part.values.push_back(values[k]);
          }
        return blocks.block_of(row);
      }

      /// Reads the row of local index @p local_row of the velocity block
      /// without its couplings to other velocity components
      /// (@p component_of_column: the component of each local column).
      void
      read_same_component_row(
        const Epetra_CrsMatrix          &matrix,
        const int                        local_row,
        const std::vector<unsigned int> &component_of_column,
        MatrixRow                       &row)
      {
        int     n_entries;
        double *values;
        int    *local_columns;
        matrix.ExtractMyRowView(local_row, n_entries, values, local_columns);
        row.index = TrilinosWrappers::global_index(matrix.RowMap(), local_row);
        const unsigned int row_component =
          component_of_column[matrix.ColMap().LID(static_cast<int>(row.index))];
        row.columns.clear();
        row.values.clear();
        for (int k = 0; k < n_entries; ++k)
          if (component_of_column[local_columns[k]] == row_component)
            {
              row.columns.push_back(
                TrilinosWrappers::global_index(matrix.ColMap(),
                                               local_columns[k]));
              row.values.push_back(values[k]);
            }
      }

      /// The multigrid settings of both blocks.
      TrilinosWrappers::PreconditionAMG::AdditionalData
      multigrid_data(const bool quadratic)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = quadratic;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        return data;
      }
    } // namespace



    StokesSolver::StokesSolver(const double       tolerance,
                               const unsigned int max_iterations)
      : tolerance(tolerance)
      , max_iterations(max_iterations)
      , comm(MPI_COMM_SELF)
    {}



    void
    StokesSolver::reinit(const BlockNumbering                 &numbering,
                         const std::vector<std::vector<bool>> &modes,
                         const MPI_Comm                        communicator)
    {
      AssertDimension(numbering.n_blocks(), 2);
      blocks         = numbering;
      velocity_owned = blocks.locally_owned_in_block(velocity_block_index);
      pressure_owned = blocks.locally_owned_in_block(pressure_block_index);
      constant_modes = modes;
      comm           = communicator;
      reset();
    }



    void
    StokesSolver::reset()
    {
      patterns_made = false;
      system        = nullptr;
    }



    void
    StokesSolver::make_block_patterns(const Matrix &matrix)
    {
      const Epetra_CrsMatrix           &epetra   = matrix.trilinos_matrix();
      const Epetra_Map                 &full_map = epetra.RowMap();
      TrilinosWrappers::SparsityPattern velocity_pattern(velocity_owned,
                                                         velocity_owned,
                                                         comm);
      TrilinosWrappers::SparsityPattern gradient_pattern(velocity_owned,
                                                         pressure_owned,
                                                         comm);
      TrilinosWrappers::SparsityPattern divergence_pattern(pressure_owned,
                                                           velocity_owned,
                                                           comm);
      const auto add = [](TrilinosWrappers::SparsityPattern &pattern,
                          const MatrixRow                   &part) {
        pattern.add_entries(part.index,
                            part.columns.begin(),
                            part.columns.end());
      };
      MatrixRow velocity_part, pressure_part;
      for (int r = 0; r < epetra.NumMyRows(); ++r)
        if (read_split_row(epetra, r, blocks, velocity_part, pressure_part) ==
            velocity_block_index)
          {
            add(velocity_pattern, velocity_part);
            add(gradient_pattern, pressure_part);
          }
        else
          add(divergence_pattern, velocity_part);
      velocity_pattern.compress();
      gradient_pattern.compress();
      divergence_pattern.compress();
      velocity_block.reinit(velocity_pattern);
      gradient_block.reinit(gradient_pattern);
      divergence_block.reinit(divergence_pattern);
      make_multigrid_pattern();

      velocity_in_full.clear();
      pressure_in_full.clear();
      for (const types::global_dof_index i : velocity_owned)
        velocity_in_full.push_back(full_map.LID(
          static_cast<int>(blocks.global_index(velocity_block_index, i))));
      for (const types::global_dof_index i : pressure_owned)
        pressure_in_full.push_back(full_map.LID(
          static_cast<int>(blocks.global_index(pressure_block_index, i))));

      inverse_velocity_diagonal.reinit(velocity_owned, comm);
      velocity_tmp.reinit(velocity_owned, comm);
      velocity_tmp2.reinit(velocity_owned, comm);
      pressure_tmp.reinit(pressure_owned, comm);
      pressure_tmp2.reinit(pressure_owned, comm);
      patterns_made = true;
    }



    void
    StokesSolver::make_multigrid_pattern()
    {
      // The component of each velocity DoF, owned (from the constant modes:
      // mode c is 1 exactly on the DoFs of component c) and then of every
      // column of the velocity block (imported from the owning rank).
      Vector owned_component(velocity_owned, comm);
      {
        unsigned int k = 0;
        for (const types::global_dof_index i : velocity_owned)
          {
            for (unsigned int c = 0; c < constant_modes.size(); ++c)
              if (constant_modes[c][k])
                owned_component(i) = c;
            ++k;
          }
      }
      owned_component.compress(VectorOperation::insert);
      const Epetra_CrsMatrix &epetra  = velocity_block.trilinos_matrix();
      const Epetra_Map       &columns = epetra.ColMap();
      IndexSet                column_set(velocity_owned.size());
      for (int c = 0; c < columns.NumMyElements(); ++c)
        column_set.add_index(TrilinosWrappers::global_index(columns, c));
      column_set.add_indices(velocity_owned);
      column_set.compress();
      Vector column_component(velocity_owned, column_set, comm);
      column_component = owned_component;
      component_of_column.resize(columns.NumMyElements());
      for (int c = 0; c < columns.NumMyElements(); ++c)
        component_of_column[c] = static_cast<unsigned int>(
          column_component(TrilinosWrappers::global_index(columns, c)));

      TrilinosWrappers::SparsityPattern pattern(velocity_owned,
                                                velocity_owned,
                                                comm);
      MatrixRow                         row;
      for (int r = 0; r < epetra.NumMyRows(); ++r)
        {
          read_same_component_row(epetra, r, component_of_column, row);
          pattern.add_entries(row.index,
                              row.columns.begin(),
                              row.columns.end());
        }
      pattern.compress();
      velocity_multigrid_block.reinit(pattern);
    }



    void
    StokesSolver::copy_multigrid_block()
    {
      // The scaled velocity block without the couplings between
      // components.
      velocity_multigrid_block = 0;
      MatrixRow row;
      for (int r = 0; r < velocity_block.trilinos_matrix().NumMyRows(); ++r)
        {
          read_same_component_row(velocity_block.trilinos_matrix(),
                                  r,
                                  component_of_column,
                                  row);
          velocity_multigrid_block.set(row.index,
                                       row.columns.size(),
                                       row.columns.data(),
                                       row.values.data());
        }
      velocity_multigrid_block.compress(VectorOperation::insert);
    }



    void
    StokesSolver::copy_blocks(const Matrix &matrix)
    {
      const Epetra_CrsMatrix &epetra = matrix.trilinos_matrix();
      velocity_block                 = 0;
      gradient_block                 = 0;
      divergence_block               = 0;
      const auto set = [](Matrix &block, const MatrixRow &part) {
        block.set(part.index,
                  part.columns.size(),
                  part.columns.data(),
                  part.values.data());
      };
      double    largest_pressure_entry = 0;
      MatrixRow velocity_part, pressure_part;
      for (int r = 0; r < epetra.NumMyRows(); ++r)
        if (read_split_row(epetra, r, blocks, velocity_part, pressure_part) ==
            velocity_block_index)
          {
            set(velocity_block, velocity_part);
            set(gradient_block, pressure_part);
          }
        else
          {
            set(divergence_block, velocity_part);
            for (const double value : pressure_part.values)
              largest_pressure_entry =
                std::max(largest_pressure_entry, std::abs(value));
          }
      velocity_block.compress(VectorOperation::insert);
      gradient_block.compress(VectorOperation::insert);
      divergence_block.compress(VectorOperation::insert);
      AssertThrow(Utilities::MPI::max(largest_pressure_entry, comm) == 0,
                  ExcMessage("The iterative Stokes solver needs a zero "
                             "pressure block (Fluid solver/Pressure element "
                             "= discontinuous linear)."));
    }



    void
    StokesSolver::build_preconditioner()
    {
      for (const types::global_dof_index i : velocity_owned)
        {
          const double d = velocity_block.diag_element(i);
          // Not positive only where the step's fields went wrong (a NaN).
          if (!(d > 0))
            throw SolveFailure("the Stokes system's velocity block has a "
                               "diagonal entry that is not positive");
          inverse_velocity_diagonal(i) = 1. / d;
        }
      inverse_velocity_diagonal.compress(VectorOperation::insert);

      divergence_block.mmult(pressure_laplacian,
                             gradient_block,
                             inverse_velocity_diagonal);

      // The diagonal scaling of the full system, from diag(A) and diag(L).
      Vector velocity_scaling(velocity_owned, comm),
        pressure_scaling(pressure_owned, comm);
      for (const types::global_dof_index i : velocity_owned)
        velocity_scaling(i) = std::sqrt(inverse_velocity_diagonal(i));
      for (const types::global_dof_index i : pressure_owned)
        {
          const double d = pressure_laplacian.diag_element(i);
          AssertThrow(d > 0,
                      ExcMessage("A pressure unknown of the Stokes system "
                                 "is coupled to no velocity."));
          pressure_scaling(i) = 1. / std::sqrt(d);
        }
      velocity_scaling.compress(VectorOperation::insert);
      pressure_scaling.compress(VectorOperation::insert);
      scaling.reinit(system->locally_owned_range_indices(), comm);
      join(velocity_scaling, pressure_scaling, scaling);

      // The blocks of the scaled system: A and L get a unit diagonal, and
      // the scaled BFBt needs no D^-1 (D = I).  The multigrid works on the
      // scaled blocks too: L's entries are about 1e-14 in SI units, where
      // ML's smoothers hardly reduce the residual.  Epetra scales in place;
      // deal.II's wrapper hands out only a const reference to its matrix.
      const auto scale_rows_and_columns =
        [](const Matrix &matrix, const Vector &rows, const Vector &columns) {
          Epetra_CrsMatrix &epetra =
            const_cast<Epetra_CrsMatrix &>(matrix.trilinos_matrix());
          epetra.LeftScale(*rows.trilinos_vector()(0));
          epetra.RightScale(*columns.trilinos_vector()(0));
        };
      scale_rows_and_columns(velocity_block,
                             velocity_scaling,
                             velocity_scaling);
      scale_rows_and_columns(gradient_block,
                             velocity_scaling,
                             pressure_scaling);
      scale_rows_and_columns(divergence_block,
                             pressure_scaling,
                             velocity_scaling);
      scale_rows_and_columns(pressure_laplacian,
                             pressure_scaling,
                             pressure_scaling);

      TrilinosWrappers::PreconditionAMG::AdditionalData velocity_data =
        multigrid_data(true);
      velocity_data.constant_modes = constant_modes;
      // Three sweeps: on the decoupled block a sweep costs a third of one on
      // A, and the third one saved more iterations than it cost (paper
      // scene's R/16 octant, the first step: 78, 72 and 62 iterations for
      // the first three solves against 89, 86 and 70 with two).
      velocity_data.smoother_sweeps = 3;
      copy_multigrid_block();
      velocity_multigrid.initialize(velocity_multigrid_block, velocity_data);
      // The Laplacian's cycle with a Chebyshev smoother of degree 4 (as the
      // single cycle for L^-1, on the first solve of the R/16 octant: 89
      // FGMRES iterations against 205 with degree 2 and 94 with degree 6).
      TrilinosWrappers::PreconditionAMG::AdditionalData pressure_data =
        multigrid_data(false);
      pressure_data.smoother_sweeps = 4;
      pressure_multigrid.initialize(pressure_laplacian, pressure_data);
    }



    StokesSolver::Report
    StokesSolver::solve(const Matrix &matrix,
                        Vector       &x,
                        const Vector &rhs,
                        const bool    loose)
    {
      if (!patterns_made || system != &matrix)
        make_block_patterns(matrix);
      system = &matrix;
      copy_blocks(matrix);
      build_preconditioner();
      full_tmp.reinit(x, true);

      // Solve S K S y = S b for y = S^-1 x.
      Vector scaled_rhs(rhs), y(x);
      scale(scaled_rhs, rhs, scaling);
      {
        double       *yy = y.begin();
        const double *xx = x.begin();
        const double *s  = scaling.begin();
        for (unsigned int i = 0; i < y.locally_owned_size(); ++i)
          yy[i] = xx[i] / s[i];
      }
      const double  rhs_norm = scaled_rhs.l2_norm();
      Report        report;
      const double  reduction = loose ? std::sqrt(tolerance) : tolerance;
      SolverControl control(max_iterations, reduction * rhs_norm, false, false);
      SolverFGMRES<Vector> fgmres(
        control, SolverFGMRES<Vector>::AdditionalData(max_iterations));
      try
        {
          fgmres.solve(ScaledSystem{*this},
                       y,
                       scaled_rhs,
                       ScaledPreconditioner{*this});
          report.converged = true;
        }
      catch (const SolverControl::NoConvergence &)
        {
          report.converged = false;
        }
      report.iterations = control.last_step();
      report.relative_residual =
        rhs_norm > 0 ? control.last_value() / rhs_norm : 0.;
      scale(x, y, scaling);
      return report;
    }



    void
    StokesSolver::vmult(Vector &dst, const Vector &src) const
    {
      scale(full_tmp, src, scaling);
      system->vmult(dst, full_tmp);
      scale(dst, dst, scaling);
    }



    void
    StokesSolver::precondition(Vector &dst, const Vector &src) const
    {
      // On the scaled blocks (A, L with unit diagonals, D = I).
      Vector &r_u = velocity_tmp, &r_p = pressure_tmp;
      split(src, r_u, r_p);

      // z_p = S^-1 r_p with S = -B A^-1 B^T.
      Vector &z_p = pressure_tmp2;
      apply_schur_inverse(z_p, r_p);
      z_p *= -1.;
      // z_u = A^-1 (r_u - B^T z_p).
      gradient_block.vmult(velocity_tmp2, z_p);
      r_u -= velocity_tmp2;
      Vector z_u(velocity_tmp2);
      velocity_multigrid.vmult(z_u, r_u);
      join(z_u, z_p, dst);
    }



    void
    StokesSolver::apply_schur_inverse(Vector &z, const Vector &r) const
    {
      // L^-1 (B A B^T) L^-1 r, the scaled BFBt with D = I.
      Vector t(r), u1(velocity_tmp2), u2(velocity_tmp2);
      apply_pressure_laplacian_inverse(t, r);
      gradient_block.vmult(u1, t);
      velocity_block.vmult(u2, u1);
      divergence_block.vmult(t, u2);
      apply_pressure_laplacian_inverse(z, t);
    }



    void
    StokesSolver::apply_pressure_laplacian_inverse(Vector       &z,
                                                   const Vector &r) const
    {
      // One multigrid cycle.  L^-1 enters the Schur approximation twice, so
      // a rougher one costs outer iterations, but an inner CG on L costs
      // more per iteration than it saves in iterations.
      pressure_multigrid.vmult(z, r);
    }



    void
    StokesSolver::split(const Vector &full,
                        Vector       &velocity,
                        Vector       &pressure) const
    {
      const double *f = full.begin();
      double       *u = velocity.begin();
      double       *p = pressure.begin();
      for (unsigned int k = 0; k < velocity_in_full.size(); ++k)
        u[k] = f[velocity_in_full[k]];
      for (unsigned int k = 0; k < pressure_in_full.size(); ++k)
        p[k] = f[pressure_in_full[k]];
    }



    void
    StokesSolver::join(const Vector &velocity,
                       const Vector &pressure,
                       Vector       &full) const
    {
      double       *f = full.begin();
      const double *u = velocity.begin();
      const double *p = pressure.begin();
      for (unsigned int k = 0; k < velocity_in_full.size(); ++k)
        f[velocity_in_full[k]] = u[k];
      for (unsigned int k = 0; k < pressure_in_full.size(); ++k)
        f[pressure_in_full[k]] = p[k];
    }
  } // namespace Fluid
} // namespace Spheroid
