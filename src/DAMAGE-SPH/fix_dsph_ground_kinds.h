/* -*- c++ -*- DAMAGE-SPH: the kinds of motion of fix dsph/ground.  Each
   kind reads its own arguments and keywords, like the sub-models of
   LAMMPS' GRANULAR package; the numbers live in LAMMPS-free headers
   (dsph_ground_sine.h, dsph_accelerogram.h), the classes here add the
   LAMMPS side: errors, the record read on rank 0, the log. */

#ifndef LMP_FIX_DSPH_GROUND_KINDS_H
#define LMP_FIX_DSPH_GROUND_KINDS_H

#include "pointers.h"

#include "dsph_accelerogram.h"
#include "dsph_ground_sine.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace DSPHGround {

  class Motion : protected Pointers {
   public:
    explicit Motion(LAMMPS *lmp) : Pointers(lmp) {}
    // the arguments after the style name, from arg[iarg]; returns the next index
    virtual int parse_args(int narg, char **arg, int iarg) = 0;
    // keyword arg[iarg], one of this kind's; returns the index after its values
    virtual int parse_keyword(int narg, char **arg, int iarg) = 0;
    // after all keywords: checks against the dimension, derived numbers
    virtual void prepare(int dimension) = 0;
    // a, v and u = x - x_ref of the driven directions at time t since the
    // fix was defined (the other directions are left as they are)
    virtual void evaluate(double t, double *a, double *v, double *u) const = 0;
    // what the motion is, in numbers, for the log (lines after "fix ID dsph/ground: ")
    virtual std::string describe() const = 0;
    // end of the given motion (later it is extrapolated) and the warning then
    virtual double end_time() const;
    virtual std::string end_message(const double *v) const;
  };

  // index of the style (0 sine, 1 file: the order of restart files), -1 if unknown
  int style_index(const char *name);
  const char *style_name(int style);
  // the style whose keyword `kw` is, -1 if none; and a style's keywords as a list
  int keyword_style(const char *kw);
  std::string keyword_list(int style);
  Motion *create(LAMMPS *lmp, int style);

  class Sine : public Motion {
   public:
    explicit Sine(LAMMPS *lmp) : Motion(lmp) {}
    int parse_args(int narg, char **arg, int iarg) override;
    int parse_keyword(int narg, char **arg, int iarg) override;
    void prepare(int dimension) override;
    void evaluate(double t, double *a, double *v, double *u) const override;
    std::string describe() const override;

   private:
    DSPH::SineGroundMotion sine;
  };

  class Record : public Motion {
   public:
    explicit Record(LAMMPS *lmp) : Motion(lmp) {}
    int parse_args(int narg, char **arg, int iarg) override;
    int parse_keyword(int narg, char **arg, int iarg) override;
    void prepare(int dimension) override;
    void evaluate(double t, double *a, double *v, double *u) const override;
    std::string describe() const override;
    double end_time() const override;
    std::string end_message(const double *v) const override;

   private:
    std::string path;
    int format = -1;    // 0 at2, 1 columns, -1 by the file's extension
    double scale = 1.0;
    int baseline_linear = 0;
    bool have_map = false;
    std::vector<int> map_dirs;         // direction of record component k
    int comp_of_dir[3] = {-1, -1, -1};    // record component driving direction c (-1: none)
    DSPH::GroundMotion motion;

    int parse_map(int narg, char **arg, int iarg);
    void read();
    void map_components(int dimension);
  };

}    // namespace DSPHGround
}    // namespace LAMMPS_NS

#endif
