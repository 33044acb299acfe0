// The structs and the progress callback of include/seat.h, field by field,
// in the header's order. Part of the raw layer: see Native.cs. Fixed-size
// arrays are ByValArray, so callers need no unsafe code.
using System;
using System.Runtime.InteropServices;

namespace Seat.Interop {

  [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
  public delegate int seat_progress_fn(IntPtr user, int stage, double fraction);

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_context_desc_t {
    public uint struct_size;
    public uint flags;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 56)]
    public byte[] reserved;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_array_t {
    public IntPtr data;
    public ulong count;
    public ulong stride_bytes;
    public int scalar_type;
    public int components;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_body_desc_t {
    public uint struct_size;
    public uint flags;
    public seat_array_t positions;
    public seat_array_t normals;
    public seat_array_t triangles;
    public seat_array_t skin_weights;
    public seat_array_t skin_joints;
    public seat_array_t joint_parents;
    public seat_array_t joint_roles;
    public seat_array_t joint_heads;
    public seat_array_t joint_tails;
    public double units_per_metre;
    public int up_axis;
    public int forward_axis;
    public double mass_kg;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 32)]
    public byte[] reserved;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_body_stats_t {
    public uint struct_size;
    public uint joint_count;
    public ulong vertex_count;
    public ulong triangle_count;
    public ulong degenerate_triangle_count;
    public double height;
    public double size;
    public double surface_area;
    public double volume;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] centre_of_mass;
    public double mass_kg;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] bbox_min;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] bbox_max;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_ROLE_CAPACITY)]
    public ulong[] role_vertex_count;
    public uint max_influences;
    public uint reserved0;
    public ulong inward_normal_count;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_joint_t {
    public int parent;
    public int role;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] head;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] tail;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_pose_t {
    public uint struct_size;
    public uint flags;
    public seat_array_t rotations;
    public int space;
    public int reserved0;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] root_translation;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 32)]
    public byte[] reserved;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_manikin_params_t {
    public uint struct_size;
    public uint flags;
    public double female;
    public double stature_m;
    public double mass_kg;
    public int pose;
    public int target_vertices;
    public seat_array_t joint_rotations;
    public seat_array_t bone_directions;
    public double units_per_metre;
    public int up_axis;
    public int forward_axis;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 32)]
    public byte[] reserved;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_importance_params_t {
    public uint struct_size;
    public uint flags;
    public uint supported_roles;
    public uint friction_edges;
    public double friction_mu;
    public double support_cone_deg;
    public double floor_band;
    public uint max_iterations;
    public uint reserved0;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_ROLE_CAPACITY)]
    public double[] role_stiffness;
    public seat_array_t importance;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 32)]
    public byte[] reserved;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_importance_summary_t {
    public uint struct_size;
    public uint iterations;
    public ulong vertex_count;
    public ulong candidate_vertices;
    public ulong loaded_vertices;
    public ulong peak_vertex;
    public int peak_role;
    public uint reserved0;
    public double body_weight_n;
    public double force_residual_n;
    public double torque_residual_nm;
    public double total_normal_force_n;
    public double loaded_area_m2;
    public double mean_pressure_pa;
    public double peak_pressure_pa;
    public double friction_share;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_ROLE_CAPACITY)]
    public double[] load_per_role_n;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_ROLE_CAPACITY)]
    public double[] vertical_load_per_role_n;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_generate_params_t {
    public uint struct_size;
    public uint flags;
    public uint model;
    public uint ransac_iterations;
    public ulong seed;
    public double supporting_distance;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_ROLE_CAPACITY)]
    public double[] softness;
    public double skin_threshold;
    public double importance_threshold;
    public double reference_penalty;
    public double angle_penalty;
    public double reference_angle_deg;
    public double parent_angle_deg;
    public double inner_width_fraction;
    public double border_width;
    public double crossed_legs_distance;
    public double back_row_share;
    public double min_edge_length;
    public double floor_height;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 64)]
    public byte[] reserved;
    // 0.5.0
    public double smoothing_factor;
    public double data_factor;
    public double laplacian_factor;
    public double regular_angle_factor;
    public double max_angle_factor;
    public double vertex_distance_factor;
    public double plane_distance_factor;
    public double min_base_height;
    public uint optimize_iterations;
    public uint reserved_0_5;
    // 0.7.0
    public uint subdivision_levels;
    public uint fit_iterations;
    public double fit_smoothing;
    public double fit_point_weight;
    public double fit_plane_weight;
    public double fit_penetration_weight;
    public double fit_pull_weight;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_face_t {
    public int kind;
    public int part;
    public int plane;
    public int column;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_plane_t {
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] centre;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] normal;
    public int part;
    public int column;
    public int method;
    public int reserved;
    public double supported_weight;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_metrics_t {
    public uint struct_size;
    public uint validity;
    public uint structure;
    public uint rows;
    public ulong supported_vertices;
    public ulong penetrating_vertices;
    public uint self_intersecting_faces;
    public uint non_convex_faces;
    public uint short_edges;
    public uint contact_iterations;
    public double total_support;
    public double total_importance;
    public double support_fraction;
    public double supported_weight_share;
    public double supported_force_share;
    public double penetration_m;
    public double min_edge_length_m;
    public double contact_load_n;
    public double contact_weight_share;
    public double contact_area_m2;
    public double contact_mean_pressure_pa;
    public double contact_peak_pressure_pa;
    public double contact_sink_m;
    public double fit_seconds;
    public double metrics_seconds;
    // 0.5.0
    public uint optimize_status;
    public uint optimize_iterations;
    public double visual_error_before;
    public double visual_error_after;
    public double total_support_before;
    public double supported_weight_share_before;
    public double optimize_kept_share;
    public double edge_shortfall_m;
    public double base_height_violation_m;
    public double base_lift_m;
    public double rectangle_deviation_m;
    public uint order_violations;
    public uint reserved_0_5;
    public double optimize_seconds;
    // 0.7.0
    public uint contact_held;
    public uint reserved_0_7;
    public uint fit_step;
    public uint armrest_left;
    public uint armrest_right;
    public uint self_intersecting_triangle_pairs;
    public double max_planarity;
    public double max_support_planarity;
    // 0.7.0: the weighted fitting
    public uint surface_status;
    public uint surface_iterations;
    public uint surface_refits;
    public uint reserved_0_7b;
    public double surface_distance_before_m;
    public double surface_distance_after_m;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_LOAD_GROUP_CAPACITY)]
    public double[] contact_load_share;
    public double control_total_support;
    public double control_supported_weight_share;
    public double control_penetration_m;
    public ulong control_penetrating_vertices;
    public uint control_validity;
    public uint control_self_intersecting_faces;
    public double control_contact_load_n;
    public double control_contact_area_m2;
    public double control_contact_mean_pressure_pa;
    public double control_contact_peak_pressure_pa;
    public double control_contact_sink_m;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = Abi.SEAT_LOAD_GROUP_CAPACITY)]
    public double[] control_contact_load_share;
    public double surface_seconds;
    public double control_max_planarity;
    public double control_max_support_planarity;
    // 0.8.0: the first fit before any refit
    public uint surface_first_validity;
    public uint surface_first_self_intersecting_triangle_pairs;
    public ulong surface_first_penetrating_vertices;
    public double surface_first_penetration_m;
  }

  // ---- the printable solid (0.7.0)
  [StructLayout(LayoutKind.Sequential)]
  public struct seat_solid_params_t {
    public uint struct_size;
    public uint flags;
    public double thickness;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 48)]
    public byte[] reserved;
  }

  [StructLayout(LayoutKind.Sequential)]
  public struct seat_solid_stats_t {
    public uint struct_size;
    public uint faces_left_out;
    public ulong vertex_count;
    public ulong triangle_count;
    public double thickness;
    public double volume;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] bbox_min;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)]
    public double[] bbox_max;
  }

}  // namespace Seat.Interop
