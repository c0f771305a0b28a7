// softmotion — explicit instantiation of the N-axis templates for the axis counts
// users have (1, 3, 6, 7 and Dynamic): every member compiles for each (Sophus's check).
#include "softmotion/softmotion.hpp"

namespace softmotion {
template struct Input<1>;
template struct Input<3>;
template struct Input<6>;
template struct Input<7>;
template struct Input<Dynamic>;
template class Trajectory<1>;
template class Trajectory<3>;
template class Trajectory<6>;
template class Trajectory<7>;
template class Trajectory<Dynamic>;
template Result calculate<1>(const Input<1>&, Trajectory<1>&, Validation*) noexcept;
template Result calculate<3>(const Input<3>&, Trajectory<3>&, Validation*) noexcept;
template Result calculate<6>(const Input<6>&, Trajectory<6>&, Validation*) noexcept;
template Result calculate<7>(const Input<7>&, Trajectory<7>&, Validation*) noexcept;
template Result calculate<Dynamic>(const Input<Dynamic>&, Trajectory<Dynamic>&, Validation*) noexcept;
template Validation validate<3>(const Input<3>&) noexcept;
template Validation validate<Dynamic>(const Input<Dynamic>&) noexcept;
template Result plan_path<3>(const PathInput<3>&, PathTrajectory<3>&, Validation*);
template Result plan_path<Dynamic>(const PathInput<Dynamic>&, PathTrajectory<Dynamic>&, Validation*);
template class PathTrajectory<3>;
template class PathTrajectory<Dynamic>;
template class OnlineGenerator<6>;
// The pose layer is not templated; its entry points are odr-used here so that each
// compiles in a translation unit of its own next to the N-axis instantiations.
void (*const kPoseEntryPoints[])() = {
    [] { PoseTrajectory t; (void)plan_pose(PoseInput{}, t); },
    [] { (void)validate(PoseInput{}); },
    [] { (void)validate(PosePathInput{}); },
    [] { PosePathTrajectory t; (void)plan_pose_path(PosePathInput{}, t); },
    [] { PoseOnlineGenerator g(0.01); PoseOutput o; (void)g.update(PoseInput{}, o); },
    [] { (void)so3::angular_motion(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()); },
};
template class OnlineGenerator<Dynamic>;
}  // namespace softmotion
