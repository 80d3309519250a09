#include "workers.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "scenarios/core/output_dir.h"
#include "scenarios/core/shards.h"

namespace scenarios::cli {
namespace fs = std::filesystem;

std::string SeedSpec(const std::vector<int>& seeds) {
  std::string s;
  for (int x : seeds) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

void RunWorkers(const WorkerOptions& w, int jobs, const fs::path& shards_dir) {
  struct Worker {
    pid_t pid = -1;
    int fd = -1;
    std::string pending;
  };
  std::vector<Worker> workers(jobs);
  std::fflush(stdout);
  for (int j = 0; j < jobs; ++j) {
    std::vector<std::string> args = {"testbed", "run", w.file, "--shard", std::to_string(j) + "/" + std::to_string(jobs),
                                     "--out", (shards_dir / std::to_string(j)).string(), "--seed", SeedSpec(w.seeds),
                                     "--gl", w.gl, "--log-level", w.log_level};
    if (w.ci) args.push_back("--ci");
    for (const std::string& o : w.overrides) {
      args.push_back("--set");
      args.push_back(o);
    }
    if (w.save_frames > 0) {
      args.push_back("--save-frames");
      args.push_back(std::to_string(w.save_frames));
    }
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      dup2(pipe_fd[1], STDOUT_FILENO);
      dup2(pipe_fd[1], STDERR_FILENO);
      close(pipe_fd[0]);
      close(pipe_fd[1]);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv("/proc/self/exe", argv.data());
      std::fprintf(stderr, "testbed: cannot start a worker: %s\n", std::strerror(errno));
      _exit(127);
    }
    close(pipe_fd[1]);
    workers[j].pid = pid;
    workers[j].fd = pipe_fd[0];
  }
  // Forward whole lines; a worker's lines stay in its order (they name their shard: "[shard j/N <scenario>]").
  int open_pipes = jobs;
  while (open_pipes > 0) {
    std::vector<pollfd> fds;
    std::vector<int> which;
    for (int j = 0; j < jobs; ++j) {
      if (workers[j].fd >= 0) {
        fds.push_back({workers[j].fd, POLLIN, 0});
        which.push_back(j);
      }
    }
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& wk = workers[which[i]];
      char buf[4096];
      const ssize_t n = read(wk.fd, buf, sizeof buf);
      if (n > 0) {
        wk.pending.append(buf, n);
        for (size_t nl; (nl = wk.pending.find('\n')) != std::string::npos;) {
          std::fwrite(wk.pending.data(), 1, nl + 1, stdout);
          wk.pending.erase(0, nl + 1);
        }
        std::fflush(stdout);
      } else if (n == 0 || errno != EINTR) {
        if (!wk.pending.empty()) std::printf("%s\n", wk.pending.c_str());
        close(wk.fd);
        wk.fd = -1;
        --open_pipes;
      }
    }
  }
  std::string failures;
  bool bad_input = false;
  for (int j = 0; j < jobs; ++j) {
    int status = 0;
    while (waitpid(workers[j].pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string what;
    if (WIFSIGNALED(status)) {
      what = std::string("died of signal ") + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
      bad_input = bad_input || WEXITSTATUS(status) == 2;
      what = "exited " + std::to_string(WEXITSTATUS(status));
    }
    if (!what.empty()) {
      failures += (failures.empty() ? "" : "; ") + std::string("worker ") + std::to_string(j) + "/" + std::to_string(jobs) +
                  " (pid " + std::to_string(workers[j].pid) + ") " + what;
    }
  }
  if (!failures.empty()) {
    throw WorkerFailure(failures + ". The seeds they finished are kept in " + shards_dir.string() +
                            "; the same command again resumes them", bad_input);
  }
}

ScenarioSummary RunInWorkers(const Scenario& scenario, const WorkerOptions& w, int jobs, SummaryOptions summary_options,
                             const fs::path& final_dir) {
  // DIR.partial is kept: its shards/ hold what an earlier, interrupted run of the same command finished.
  OutputDir out(final_dir, OutputDir::Staging::kKeep);
  const fs::path shards_dir = out.staging() / "shards";
  for (const auto& e : fs::directory_iterator(out.staging())) {
    if (e.path() != shards_dir) fs::remove_all(e.path());  // an interrupted merge's copies
  }
  RunWorkers(w, jobs, shards_dir);
  std::vector<fs::path> dirs;
  for (int j = 0; j < jobs; ++j) dirs.push_back(shards_dir / std::to_string(j));
  const std::vector<ShardManifest> manifests = CheckShards(dirs);
  const ScenarioSummary summary = MergeShards(scenario, dirs, manifests, summary_options, out);
  fs::remove_all(shards_dir);
  out.Commit();
  return summary;
}


}  // namespace scenarios::cli
