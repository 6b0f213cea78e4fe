#include "glossa/biomech/TongueFrames_csv.h"

#include <algorithm>
#include <cstdio>

namespace glossa::biomech {

std::string motionCsv(const std::vector<TongueFrame>& frames, const TongueSurface& surf, const Mesh& mesh) {
    std::string out =
        "time_s,TT_x_mm,TT_y_mm,TB_x_mm,TB_y_mm,TD_x_mm,TD_y_mm,TR_x_mm,TR_y_mm,area_cm2,penetration_mm,contact_force_"
        "n\n";
    char buf[64];
    for (const auto& f : frames) {
        std::snprintf(buf, sizeof buf, "%.4f", f.time_s);
        out += buf;
        for (int l : surf.landmarks) {
            std::snprintf(buf, sizeof buf, ",%.4f,%.4f", f.x[l].x() * 1e3, f.x[l].y() * 1e3);
            out += buf;
        }
        std::snprintf(buf, sizeof buf, ",%.5f,%.4f,%.4f\n", mesh.area(f.x) * 1e4, f.penetration_m * 1e3,
                      f.contact_force_n);
        out += buf;
    }
    return out;
}

std::string contoursCsv(const std::vector<TongueFrame>& frames, const TongueSurface& surf) {
    std::string out = "time_s,point,x_mm,y_mm\n";
    char buf[80];
    for (const auto& f : frames)
        for (size_t k = 0; k < surf.contour.size(); ++k) {
            const auto& p = f.x[surf.contour[k]];
            std::snprintf(buf, sizeof buf, "%.4f,%zu,%.4f,%.4f\n", f.time_s, k, p.x() * 1e3, p.y() * 1e3);
            out += buf;
        }
    return out;
}

std::string forcesCsv(const std::vector<TongueFrame>& frames, const TongueModel& model) {
    std::string out = "time_s";
    for (const auto& m : model.muscles) out += "," + m.name + "_n";
    out += ",contact_n\n";
    char buf[48];
    for (const auto& f : frames) {
        std::snprintf(buf, sizeof buf, "%.4f", f.time_s);
        out += buf;
        for (size_t m = 0; m < model.muscles.size(); ++m) {
            std::snprintf(buf, sizeof buf, ",%.4f", m < f.muscle_force_n.size() ? f.muscle_force_n[m] : 0.0);
            out += buf;
        }
        std::snprintf(buf, sizeof buf, ",%.4f\n", f.contact_force_n);
        out += buf;
    }
    return out;
}

std::string peakForcesReport(const std::vector<TongueFrame>& frames, const TongueModel& model) {
    std::string out;
    char buf[160];
    for (size_t m = 0; m < model.muscles.size(); ++m) {
        double peak = 0, at = 0;
        for (const auto& f : frames)
            if (m < f.muscle_force_n.size() && f.muscle_force_n[m] > peak) {
                peak = f.muscle_force_n[m];
                at = f.time_s;
            }
        std::snprintf(buf, sizeof buf, "render: %-4s peak force %6.2f N of %6.1f N (%3.0f %%) at %.3f s\n",
                      model.muscles[m].name.c_str(), peak, model.muscles[m].max_force_n,
                      100 * peak / model.muscles[m].max_force_n, at);
        out += buf;
    }
    double contact = 0, depth = 0;
    for (const auto& f : frames) {
        contact = std::max(contact, f.contact_force_n);
        depth = std::max(depth, f.penetration_m);
    }
    std::snprintf(buf, sizeof buf, "render: contact peak %.2f N, penetration peak %.3f mm\n", contact, depth * 1e3);
    return out + buf;
}

}  // namespace glossa::biomech
