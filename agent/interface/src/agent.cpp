#include "haif/agent/agent.hpp"

namespace haif::agent {

const char* task_name(Task task) { return task == Task::Explore ? "explore" : "reach_goal"; }

}  // namespace haif::agent
