// Starts PETSc once for the whole test run (a Catch2 event listener: the Catch2 main is linked,
// never compiled here, docs/architecture.md, "Build and dependencies") and checks the session
// helpers. CTest runs each test case as its own process, two at a time, and every one starts MPI:
// Open MPI's singleton start-up creates and removes one session directory per user under /tmp,
// and two processes doing so at once can fail ("mkdir ... File exists", orte_init failed). Each
// test process therefore gets a session directory base of its own (OMPI_MCA_orte_tmpdir_base),
// removed when the run ends, unless the caller set one.
#include "linear_solvers/petsc_session.hpp"

#define CATCH_CONFIG_EXTERNAL_INTERFACES // the listener base classes
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace {

struct PetscListener : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testRunStarting(Catch::TestRunInfo const&) override {
    if (std::getenv("OMPI_MCA_orte_tmpdir_base") == nullptr) {
      std::string base = (std::filesystem::temp_directory_path() / "mpslab-ompi-XXXXXX").string();
      if (mkdtemp(base.data()) != nullptr) {
        setenv("OMPI_MCA_orte_tmpdir_base", base.c_str(), 1);
        own_base = base;
      }
    }
    session = std::make_unique<mpslab::PetscSession>();
  }
  void testRunEnded(Catch::TestRunStats const&) override {
    session.reset();
    if (!own_base.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(own_base, ec);
    }
  }
  std::unique_ptr<mpslab::PetscSession> session;
  std::string own_base;
};

} // namespace

CATCH_REGISTER_LISTENER(PetscListener)

TEST_CASE("PETSc session: active during the tests, one rank, nested sessions are harmless",
          "[linear_solvers][petsc]") {
  CHECK(mpslab::PetscSession::active());
  CHECK(mpslab::mpi_rank() == 0);
  CHECK(mpslab::mpi_size() == 1);
  { mpslab::PetscSession nested; } // does not own the state: must not finalise it
  CHECK(mpslab::PetscSession::active());
}
