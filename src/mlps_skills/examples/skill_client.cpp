// Calls a skill action server, prints feedback, and optionally cancels after a few feedbacks:
//   rosrun mlps_skills skill_client_example /skills/door 0.4            # run to the end
//   rosrun mlps_skills skill_client_example /skills/door -0.9 --cancel-after 3
#include <actionlib/client/simple_action_client.h>
#include <mlps_msgs/ExecuteSkillAction.h>
#include <ros/ros.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "skill_client_example", ros::init_options::AnonymousName);
  if (argc < 2) {
    std::fprintf(stderr, "usage: skill_client_example <action server> [z...] [--cancel-after N]\n");
    return 2;
  }
  const std::string server = argv[1];
  mlps_msgs::ExecuteSkillGoal goal;
  int cancel_after = -1;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cancel-after" && i + 1 < argc)
      cancel_after = std::stoi(argv[++i]);
    else
      goal.z.push_back(std::stod(a));
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  actionlib::SimpleActionClient<mlps_msgs::ExecuteSkillAction> client(server, false);
  if (!client.waitForServer(ros::Duration(10))) {
    std::fprintf(stderr, "no action server %s\n", server.c_str());
    return 1;
  }
  int feedbacks = 0;
  client.sendGoal(goal, {}, {}, [&](const mlps_msgs::ExecuteSkillFeedbackConstPtr& f) {
    std::printf("feedback: step %u, return %.3f\n", f->step, f->return_so_far);
    if (++feedbacks == cancel_after) {
      std::printf("canceling\n");
      client.cancelGoal();
    }
  });
  client.waitForResult(ros::Duration(120));
  const auto r = client.getResult();
  // ExecuteSkill.action's outcome values; 0 (UNKNOWN) is never sent by skill_server.
  static const char* names[] = {"UNKNOWN",   "SUCCEEDED", "TIMED_OUT", "FAILED",
                                "PREEMPTED", "REJECTED",  "ABORTED"};
  std::printf("state %s, outcome %s: %s (steps %u, return %.3f)\n",
              client.getState().toString().c_str(), r && r->outcome < 7 ? names[r->outcome] : "?",
              r ? r->message.c_str() : "", r ? r->steps : 0, r ? r->total_return : 0.0);
  return r && r->outcome == mlps_msgs::ExecuteSkillResult::SUCCEEDED ? 0 : 1;
}
