/*
 * GENERATED FILE - DO NOT EDIT. Registry table hb_registry_shipped.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive)
 * Models: arruda_boyce, fung, gent, linear_elastic, mooney_rivlin, neo_hookean, newtonian, ogden, quadratic_kv, yang_church, yeoh
 */
#include "hb_registry.h"

#include "hb_model_arruda_boyce.h"
#include "hb_model_fung.h"
#include "hb_model_gent.h"
#include "hb_model_linear_elastic.h"
#include "hb_model_mooney_rivlin.h"
#include "hb_model_neo_hookean.h"
#include "hb_model_newtonian.h"
#include "hb_model_ogden.h"
#include "hb_model_quadratic_kv.h"
#include "hb_model_yang_church.h"
#include "hb_model_yeoh.h"

static const hb_param_info hb_arruda_boyce_params[] = {
    {"shear_modulus", "Pa", "chain shear modulus mu (the linear modulus is larger, see linear_shear_modulus)", 100000.0, 0.0, 10000000000.0},
    {"locking_stretch", "1", "locking stretch lambda_m", 2.8, 1.01, 1000.0},
};
const hb_model hb_model_arruda_boyce = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "arruda_boyce",
    .description = "Arruda-Boyce eight-chain solid, standard five-term series in I1",
    .reference = "Arruda & Boyce (1993), J. Mech. Phys. Solids 41, 389",
    .law = "strain_energy",
    .method = "closed_form",
    .spec_path = "derive/models/arruda_boyce.toml",
    .spec_sha256 = "4fb6758b6bf1fc93c75f23792c17fb8763a232c684bd85b0691dba2e1b7c5c8e",
    .verified_rel_error = 2.128e-15,
    .n_params = 2,
    .params = hb_arruda_boyce_params,
    .shear_modulus = hb_arruda_boyce_shear_modulus,
    .domain = hb_arruda_boyce_domain,
    .elastic = hb_arruda_boyce_elastic,
    .elastic_d2 = hb_arruda_boyce_elastic_d2,
    .elastic_dp = hb_arruda_boyce_elastic_dp,
    .stress = hb_arruda_boyce_stress,
};

static const hb_param_info hb_fung_params[] = {
    {"shear_modulus", "Pa", "ground-state shear modulus mu", 100000.0, 0.0, 10000000000.0},
    {"alpha", "1", "exponential stiffening parameter alpha", 0.5, 0.0001, 100.0},
};
const hb_model hb_model_fung = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "fung",
    .description = "Fung exponential solid, W = mu/(2 alpha) (exp(alpha (I1 - 3)) - 1)",
    .reference = "Fung (1993), Biomechanics: Mechanical Properties of Living Tissues",
    .law = "strain_energy",
    .method = "quadrature:gauss_legendre_20_adaptive_log",
    .spec_path = "derive/models/fung.toml",
    .spec_sha256 = "980ba24522d118a22a50f2e003ce6e511e6785a1bde4543d92b7c54780cdacb4",
    .verified_rel_error = 7.202e-14,
    .n_params = 2,
    .params = hb_fung_params,
    .shear_modulus = hb_fung_shear_modulus,
    .domain = hb_fung_domain,
    .elastic = hb_fung_elastic,
    .elastic_d2 = hb_fung_elastic_d2,
    .elastic_dp = hb_fung_elastic_dp,
    .stress = hb_fung_stress,
};

static const hb_param_info hb_gent_params[] = {
    {"shear_modulus", "Pa", "ground-state shear modulus mu", 100000.0, 0.0, 10000000000.0},
    {"locking_invariant", "1", "limiting value Jm of I1 - 3", 10.0, 0.001, 1000000.0},
};
const hb_model hb_model_gent = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "gent",
    .description = "Gent limiting-chain-extensibility solid, W = -(mu Jm/2) ln(1 - (I1 - 3)/Jm)",
    .reference = "Gent (1996), Rubber Chem. Technol. 69, 59",
    .law = "strain_energy",
    .method = "quadrature:gauss_legendre_20_adaptive_log",
    .spec_path = "derive/models/gent.toml",
    .spec_sha256 = "539084229dccd9b5cf65324d4d49f27e33b4ba5ad61e8b316855dbe84fcd7ec1",
    .verified_rel_error = 3.581e-15,
    .n_params = 2,
    .params = hb_gent_params,
    .shear_modulus = hb_gent_shear_modulus,
    .domain = hb_gent_domain,
    .elastic = hb_gent_elastic,
    .elastic_d2 = hb_gent_elastic_d2,
    .elastic_dp = hb_gent_elastic_dp,
    .stress = hb_gent_stress,
};

static const hb_param_info hb_linear_elastic_params[] = {
    {"shear_modulus", "Pa", "shear modulus eta", 100000.0, 0.0, 10000000000.0},
};
const hb_model hb_model_linear_elastic = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "linear_elastic",
    .description = "Generalized Hooke's law T_e = 2 eta E - P I with the linear strain tensor",
    .reference = "Gaudron, Warnez & Johnsen (2015) eqs (A5)-(A8); Hoger & Johnson (1995)",
    .law = "stress_difference",
    .method = "closed_form",
    .spec_path = "derive/models/linear_elastic.toml",
    .spec_sha256 = "74978d08d2304c959aa357101a3979055bc4ebb7fbe99cb5f8fed97037414848",
    .verified_rel_error = 3.488e-16,
    .n_params = 1,
    .params = hb_linear_elastic_params,
    .shear_modulus = hb_linear_elastic_shear_modulus,
    .domain = hb_linear_elastic_domain,
    .elastic = hb_linear_elastic_elastic,
    .elastic_d2 = hb_linear_elastic_elastic_d2,
    .elastic_dp = hb_linear_elastic_elastic_dp,
    .stress = hb_linear_elastic_stress,
};

static const hb_param_info hb_mooney_rivlin_params[] = {
    {"shear_modulus_1", "Pa", "coefficient eta1 of I1 - 3", 90000.0, 0.0, 10000000000.0},
    {"shear_modulus_2", "Pa", "coefficient eta2 of I2 - 3", 10000.0, 0.0, 10000000000.0},
};
const hb_model hb_model_mooney_rivlin = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "mooney_rivlin",
    .description = "Mooney-Rivlin solid, W = eta1/2 (I1 - 3) + eta2/2 (I2 - 3), eta = eta1 + eta2",
    .reference = "Gaudron, Warnez & Johnsen (2015) eq. (A1), (A4) corrected (docs/errata.md); Mooney (1940), Rivlin (1948)",
    .law = "strain_energy",
    .method = "closed_form",
    .spec_path = "derive/models/mooney_rivlin.toml",
    .spec_sha256 = "dcef95a249004f7db2b71374586aebe93839d9cafd51afb6a1d4de8145168cd2",
    .verified_rel_error = 4.203e-16,
    .n_params = 2,
    .params = hb_mooney_rivlin_params,
    .shear_modulus = hb_mooney_rivlin_shear_modulus,
    .domain = hb_mooney_rivlin_domain,
    .elastic = hb_mooney_rivlin_elastic,
    .elastic_d2 = hb_mooney_rivlin_elastic_d2,
    .elastic_dp = hb_mooney_rivlin_elastic_dp,
    .stress = hb_mooney_rivlin_stress,
};

static const hb_param_info hb_neo_hookean_params[] = {
    {"shear_modulus", "Pa", "linear shear modulus eta", 100000.0, 0.0, 10000000000.0},
};
const hb_model hb_model_neo_hookean = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "neo_hookean",
    .description = "Neo-Hookean solid, W = eta/2 (I1 - 3): one-parameter finite-strain elasticity",
    .reference = "Gaudron, Warnez & Johnsen (2015) eq. (2.18); Treloar (1943)",
    .law = "strain_energy",
    .method = "closed_form",
    .spec_path = "derive/models/neo_hookean.toml",
    .spec_sha256 = "3b7960ea36e11386081d9a580a9b42475ba18b2c0bb668e6b967e6a266dbb7e7",
    .verified_rel_error = 3.423e-16,
    .n_params = 1,
    .params = hb_neo_hookean_params,
    .shear_modulus = hb_neo_hookean_shear_modulus,
    .domain = hb_neo_hookean_domain,
    .elastic = hb_neo_hookean_elastic,
    .elastic_d2 = hb_neo_hookean_elastic_d2,
    .elastic_dp = hb_neo_hookean_elastic_dp,
    .stress = hb_neo_hookean_stress,
};

const hb_model hb_model_newtonian = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "newtonian",
    .description = "No elasticity: a Newtonian liquid (E = 0)",
    .reference = "Gaudron, Warnez & Johnsen (2015), eta = 0 in eq. (2.17)",
    .law = "none",
    .method = "closed_form",
    .spec_path = "derive/models/newtonian.toml",
    .spec_sha256 = "26d8d2c76d18b28e17b9dd3159d17c6e65adbc6ed595247deb90dea8cab311cb",
    .verified_rel_error = 0.0,
    .n_params = 0,
    .params = NULL,
    .shear_modulus = hb_newtonian_shear_modulus,
    .domain = hb_newtonian_domain,
    .elastic = hb_newtonian_elastic,
    .elastic_d2 = hb_newtonian_elastic_d2,
    .elastic_dp = hb_newtonian_elastic_dp,
    .stress = hb_newtonian_stress,
};

static const hb_param_info hb_ogden_params[] = {
    {"shear_modulus", "Pa", "linear shear modulus mu", 100000.0, 0.0, 10000000000.0},
    {"alpha", "1", "exponent alpha (alpha = 2 is neo-Hookean)", 3.0, 0.1, 30.0},
};
const hb_model hb_model_ogden = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "ogden",
    .description = "One-term Ogden solid, W = 2 mu/alpha^2 (l1^alpha + l2^alpha + l3^alpha - 3)",
    .reference = "Ogden (1972), Proc. R. Soc. Lond. A 326, 565",
    .law = "stretch_energy",
    .method = "quadrature:gauss_legendre_20_adaptive_log",
    .spec_path = "derive/models/ogden.toml",
    .spec_sha256 = "cb97dec896e4eb8778a3fb3e9ec4ad143585362ce18b2ac8f1c2bb8614a23dd7",
    .verified_rel_error = 4.379e-15,
    .n_params = 2,
    .params = hb_ogden_params,
    .shear_modulus = hb_ogden_shear_modulus,
    .domain = hb_ogden_domain,
    .elastic = hb_ogden_elastic,
    .elastic_d2 = hb_ogden_elastic_d2,
    .elastic_dp = hb_ogden_elastic_dp,
    .stress = hb_ogden_stress,
};

static const hb_param_info hb_quadratic_kv_params[] = {
    {"shear_modulus", "Pa", "ground-state shear modulus mu", 100000.0, 0.0, 10000000000.0},
    {"alpha", "1", "strain-stiffening parameter alpha", 0.1, 0.0, 1000.0},
};
const hb_model hb_model_quadratic_kv = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "quadratic_kv",
    .description = "Quadratic-law Kelvin-Voigt, W = mu/2 [(I1 - 3) + alpha/2 (I1 - 3)^2]",
    .reference = "Yang, Cramer & Franck (2020), J. Mech. Phys. Solids 137, 103872",
    .law = "strain_energy",
    .method = "closed_form",
    .spec_path = "derive/models/quadratic_kv.toml",
    .spec_sha256 = "284303a779dbff3c81f6d917a2b91bf4e15eda3f83048131b6d1666597ffaef5",
    .verified_rel_error = 6.401e-16,
    .n_params = 2,
    .params = hb_quadratic_kv_params,
    .shear_modulus = hb_quadratic_kv_shear_modulus,
    .domain = hb_quadratic_kv_domain,
    .elastic = hb_quadratic_kv_elastic,
    .elastic_d2 = hb_quadratic_kv_elastic_d2,
    .elastic_dp = hb_quadratic_kv_elastic_dp,
    .stress = hb_quadratic_kv_stress,
};

static const hb_param_info hb_yang_church_params[] = {
    {"shear_modulus", "Pa", "shear modulus eta", 100000.0, 0.0, 10000000000.0},
};
const hb_model hb_model_yang_church = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "yang_church",
    .description = "Infinitesimal-strain linear Kelvin-Voigt elasticity of Yang & Church (2005)",
    .reference = "Gaudron, Warnez & Johnsen (2015) eqs (A9)-(A10); Yang & Church (2005)",
    .law = "stress_difference",
    .method = "closed_form",
    .spec_path = "derive/models/yang_church.toml",
    .spec_sha256 = "5df7409e110374d62284851cc84758920d9ba19c2424d10d2774912638caff14",
    .verified_rel_error = 4.391e-16,
    .n_params = 1,
    .params = hb_yang_church_params,
    .shear_modulus = hb_yang_church_shear_modulus,
    .domain = hb_yang_church_domain,
    .elastic = hb_yang_church_elastic,
    .elastic_d2 = hb_yang_church_elastic_d2,
    .elastic_dp = hb_yang_church_elastic_dp,
    .stress = hb_yang_church_stress,
};

static const hb_param_info hb_yeoh_params[] = {
    {"c1", "Pa", "first coefficient (eta = 2 c1)", 50000.0, 0.0, 10000000000.0},
    {"c2", "Pa", "second coefficient", 1000.0, 0.0, 10000000000.0},
    {"c3", "Pa", "third coefficient", 10.0, 0.0, 10000000000.0},
};
const hb_model hb_model_yeoh = {
    .abi_version = HB_MODEL_ABI_VERSION,
    .name = "yeoh",
    .description = "Three-term Yeoh solid, W = c1 (I1 - 3) + c2 (I1 - 3)^2 + c3 (I1 - 3)^3",
    .reference = "Yeoh (1993), Rubber Chem. Technol. 66, 754",
    .law = "strain_energy",
    .method = "closed_form",
    .spec_path = "derive/models/yeoh.toml",
    .spec_sha256 = "65d55fc05b1e0e7b9d5f1c271ae500e70a39f917b6b5562c27362b0e2b3493ef",
    .verified_rel_error = 1.078e-15,
    .n_params = 3,
    .params = hb_yeoh_params,
    .shear_modulus = hb_yeoh_shear_modulus,
    .domain = hb_yeoh_domain,
    .elastic = hb_yeoh_elastic,
    .elastic_d2 = hb_yeoh_elastic_d2,
    .elastic_dp = hb_yeoh_elastic_dp,
    .stress = hb_yeoh_stress,
};

const hb_model *const hb_registry_shipped[] = {
    &hb_model_arruda_boyce,
    &hb_model_fung,
    &hb_model_gent,
    &hb_model_linear_elastic,
    &hb_model_mooney_rivlin,
    &hb_model_neo_hookean,
    &hb_model_newtonian,
    &hb_model_ogden,
    &hb_model_quadratic_kv,
    &hb_model_yang_church,
    &hb_model_yeoh,
    NULL,
};
