#include "tools/world/recorder.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "shared/core/walls_io.hpp"

namespace pecman::world {
namespace {

core::Error fileError(const std::string& path, int e) {
  return core::makeError("--record: " + path + ": " + std::strerror(e));
}

}  // namespace

core::Result<std::unique_ptr<Recorder>> Recorder::open(const std::string& dir, const WorldSim& world) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return core::makeError("--record: cannot create " + dir + ": " + ec.message());
  if (auto w = core::saveWallsFile(world.walls(), dir + "/walls.txt"); !w) return core::makeError("--record: " + w.error().message);
  std::FILE* f[3] = {nullptr, nullptr, nullptr};
  const char* names[3] = {"poses.csv", "pedestrians.csv", "collisions.csv"};
  const char* headers[3] = {"t,robot,x,y,yaw,v,w,blocked\n", "t,id,x,y\n", "t,robot,kind,other,x,y\n"};
  for (int i = 0; i < 3; ++i) {
    const std::string path = dir + "/" + names[i];
    f[i] = std::fopen(path.c_str(), "w");
    if (f[i] == nullptr) {
      const int e = errno;
      for (int j = 0; j < i; ++j) std::fclose(f[j]);
      return fileError(path, e);
    }
    std::fputs(headers[i], f[i]);
  }
  return std::unique_ptr<Recorder>(new Recorder(dir, f[0], f[1], f[2]));
}

Recorder::Recorder(std::string dir, std::FILE* poses, std::FILE* peds, std::FILE* collisions)
    : dir_(std::move(dir)), poses_(poses), peds_(peds), collisions_(collisions) {}

Recorder::~Recorder() {
  for (std::FILE* f : {poses_, peds_, collisions_}) std::fclose(f);
}

void Recorder::sample(const WorldSim& w) {
  const double t = w.time();
  for (const RobotBody& r : w.robots()) {
    std::fprintf(poses_, "%.3f,%s,%.4f,%.4f,%.4f,%.3f,%.3f,%d\n", t, r.name.c_str(), r.pose.x, r.pose.y, r.pose.yaw,
                 r.twist.v, r.twist.w, r.blocked ? 1 : 0);
  }
  const auto& peds = w.pedestrians();
  for (std::size_t k = 0; k < peds.size(); ++k) {
    std::fprintf(peds_, "%.3f,%zu,%.3f,%.3f\n", t, k, peds[k].pos.x(), peds[k].pos.y());
  }
}

void Recorder::contact(const WorldSim& w, const Contact& c) {
  std::string other;
  if (c.kind == Contact::Kind::kRobot) other = w.robots()[static_cast<std::size_t>(c.other)].name;
  if (c.kind == Contact::Kind::kPedestrian) other = std::to_string(c.other);
  std::fprintf(collisions_, "%.3f,%s,%s,%s,%.4f,%.4f\n", c.t, w.robots()[c.robot].name.c_str(), toString(c.kind),
               other.c_str(), c.at.x(), c.at.y());
  std::fflush(collisions_);
}

core::Result<void> Recorder::writeSummary(const nlohmann::json& summary) {
  for (std::FILE* f : {poses_, peds_, collisions_}) std::fflush(f);
  const std::string path = dir_ + "/world-summary.json";
  std::ofstream out(path);
  out << summary.dump(2) << "\n";
  out.close();
  if (!out) return fileError(path, errno);
  return {};
}

nlohmann::json robotSummary(const RobotBody& r) {
  nlohmann::json j;
  j["name"] = r.name;
  const RobotStats& s = r.stats;
  if (r.goal) {
    j["goal"] = {r.goal->x(), r.goal->y()};
    j["reached_goal"] = s.reached;
    j["reached_t"] = s.reached ? nlohmann::json(s.reached_t) : nlohmann::json(nullptr);
    j["min_goal_distance"] = s.min_goal_distance;
  } else {
    j["goal"] = nullptr;
    j["reached_goal"] = nullptr;
  }
  j["distance_m"] = s.distance;
  j["final_pose"] = {{"x", r.pose.x}, {"y", r.pose.y}, {"yaw", r.pose.yaw}};
  j["wall_collisions"] = s.wall_collisions;
  j["wall_blocked_steps"] = s.wall_blocked_steps;
  j["robot_contacts"] = s.robot_contacts;
  j["robot_contact_steps"] = s.robot_contact_steps;
  j["pedestrian_contacts"] = s.pedestrian_contacts;
  j["pedestrian_contacts_driving"] = s.pedestrian_contacts_driving;
  j["pedestrian_contact_steps"] = s.pedestrian_contact_steps;
  const auto gap = [](double g) { return std::isfinite(g) ? nlohmann::json(g) : nlohmann::json(nullptr); };
  j["min_robot_gap_m"] = gap(s.min_robot_gap);
  j["min_pedestrian_gap_m"] = gap(s.min_pedestrian_gap);
  return j;
}

}  // namespace pecman::world
