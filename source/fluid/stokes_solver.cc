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
      /// The scaled system and the scaled preconditioner as the two
      /// operators the Krylov method asks for.
      struct ScaledSystem
      {
        const StokesSolver &solver;
        void
        vmult(FlowVector &dst, const FlowVector &src) const
        {
          solver.vmult(dst, src);
        }
      };

      struct ScaledPreconditioner
      {
        const StokesSolver &solver;
        void
        vmult(FlowVector &dst, const FlowVector &src) const
        {
          solver.precondition(dst, src);
        }
      };

      /// dst_i = a_i / b_i on the local entries.
      void
      divide(FlowVector &dst, const FlowVector &a, const FlowVector &b)
      {
        for (unsigned int block = 0; block < dst.n_blocks(); ++block)
          {
            double       *d = dst.block(block).begin();
            const double *x = a.block(block).begin();
            const double *y = b.block(block).begin();
            for (unsigned int i = 0; i < dst.block(block).locally_owned_size();
                 ++i)
              d[i] = x[i] / y[i];
          }
      }

      /// One locally owned row of a matrix, in global indices.
      struct MatrixRow
      {
        types::global_dof_index              index = 0;
        std::vector<types::global_dof_index> columns;
        std::vector<double>                  values;
      };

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
    StokesSolver::reinit(const IndexSet                       &velocity_dofs,
                         const IndexSet                       &pressure_dofs,
                         const std::vector<std::vector<bool>> &modes,
                         const MPI_Comm                        communicator)
    {
      velocity_owned = velocity_dofs;
      pressure_owned = pressure_dofs;
      constant_modes = modes;
      comm           = communicator;
      patterns_made  = false;
      system         = nullptr;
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
    StokesSolver::copy_blocks(const FlowMatrix &matrix)
    {
      AssertDimension(matrix.n_block_rows(), 2);
      AssertThrow(matrix.block(1, 1).linfty_norm() == 0,
                  ExcMessage("The iterative Stokes solver needs a zero "
                             "pressure block (Fluid solver/Pressure element "
                             "= discontinuous linear)."));
      // Same pattern as the last copy: the values only.
      velocity_block.copy_from(matrix.block(0, 0));
      gradient_block.copy_from(matrix.block(0, 1));
      divergence_block.copy_from(matrix.block(1, 0));
      if (!patterns_made)
        {
          make_multigrid_pattern();
          inverse_velocity_diagonal.reinit(velocity_owned, comm);
          velocity_tmp.reinit(velocity_owned, comm);
          velocity_tmp2.reinit(velocity_owned, comm);
          pressure_tmp.reinit(pressure_owned, comm);
          pressure_tmp2.reinit(pressure_owned, comm);
          patterns_made = true;
        }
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
      scaling.reinit({velocity_owned, pressure_owned}, comm);
      scaling.block(0) = velocity_scaling;
      scaling.block(1) = pressure_scaling;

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
      // A, and the third saves more outer iterations than it costs.
      velocity_data.smoother_sweeps = 3;
      copy_multigrid_block();
      velocity_multigrid.initialize(velocity_multigrid_block, velocity_data);
      // The Laplacian's cycle with a Chebyshev smoother of degree 4: the
      // single cycle for L^-1 needs a strong smoother (doc/fluid-model.md).
      TrilinosWrappers::PreconditionAMG::AdditionalData pressure_data =
        multigrid_data(false);
      pressure_data.smoother_sweeps = 4;
      pressure_multigrid.initialize(pressure_laplacian, pressure_data);
    }



    StokesSolver::Report
    StokesSolver::solve(const FlowMatrix &matrix,
                        FlowVector       &x,
                        const FlowVector &rhs,
                        const bool        loose)
    {
      system = &matrix;
      copy_blocks(matrix);
      build_preconditioner();
      full_tmp.reinit(x, true);

      // Solve S K S y = S b for y = S^-1 x.
      FlowVector scaled_rhs(rhs), y(x);
      scaled_rhs.scale(scaling);
      divide(y, x, scaling);
      const double  rhs_norm = scaled_rhs.l2_norm();
      Report        report;
      const double  reduction = loose ? std::sqrt(tolerance) : tolerance;
      SolverControl control(max_iterations, reduction * rhs_norm, false, false);
      SolverFGMRES<FlowVector> fgmres(
        control, SolverFGMRES<FlowVector>::AdditionalData(max_iterations));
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
      x = y;
      x.scale(scaling);
      return report;
    }



    void
    StokesSolver::vmult(FlowVector &dst, const FlowVector &src) const
    {
      full_tmp = src;
      full_tmp.scale(scaling);
      system->vmult(dst, full_tmp);
      dst.scale(scaling);
    }



    void
    StokesSolver::precondition(FlowVector &dst, const FlowVector &src) const
    {
      // On the scaled blocks (A, L with unit diagonals, D = I).
      Vector &r_u = velocity_tmp;
      r_u         = src.block(0);

      // z_p = S^-1 r_p with S = -B A^-1 B^T.
      Vector &z_p = pressure_tmp2;
      apply_schur_inverse(z_p, src.block(1));
      z_p *= -1.;
      // z_u = A^-1 (r_u - B^T z_p).
      gradient_block.vmult(velocity_tmp2, z_p);
      r_u -= velocity_tmp2;
      velocity_multigrid.vmult(dst.block(0), r_u);
      dst.block(1) = z_p;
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



  } // namespace Fluid
} // namespace Spheroid
