// Firmware - the float instantiations of the pose-only functions every generated solver has (any hinge
// layout, any ring count). Included inside the solver's namespace by each firmware source.
template Vec<float, 6> solve_6x6<float>(const Eigen::Matrix<float, 6, 6>& A, const Vec<float, 6>& b) noexcept;
template Vec<float, 6> leg_lengths<float>(const Vec<float, 6>& pose) noexcept;
template Eigen::Matrix<float, 6, 6> leg_jacobian<float>(const Vec<float, 6>& pose) noexcept;
template Vec<float, 6> leg_rates<float>(const Vec<float, 6>& pose, const Vec<float, 6>& pose_rate) noexcept;
template Vec<float, 6> leg_accelerations<float>(const Vec<float, 6>& pose, const Vec<float, 6>& pose_rate,
                                                const Vec<float, 6>& pose_acc) noexcept;
template Vec<float, 6> forward_kinematics_step<float>(const Vec<float, 6>& legs, const Vec<float, 6>& pose) noexcept;
template Vec<float, 6> forward_kinematics<float>(const Vec<float, 6>& legs, const Vec<float, 6>& guess) noexcept;
template float assembly_mode_ok<float>(const Vec<float, 6>& pose) noexcept;
template void workspace_margin<float>(const Vec<float, 6>& pose, float& margin, float& limit) noexcept;
