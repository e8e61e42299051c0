// liggghts-clay: the stock LIGGGHTS 3.8 engine with 'model clay' and
// 'tangential clay' registered (clay_register.cpp). Same command line as
// 'liggghts': liggghts-clay -in deck [-var name value ...].
#include "input.h"
#include "lammps.h"

#include <mpi.h>

extern "C" int liggghts_clay_registered();

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  (void)liggghts_clay_registered();
  auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
