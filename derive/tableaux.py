#!/usr/bin/env python3
"""Single source of truth for the Runge–Kutta tableaux of src/rk/.

Holds every coefficient as an exact rational or as a long decimal string, checks the
row-sum condition c_i = sum_j a_ij and the order conditions (all rooted trees up to the
claimed order) for the propagated weights b, the embedded weights bhat and the dense-output
polynomials b_i(theta), and emits generated/hb_rk_tableaux.h with correctly rounded doubles.

    python3 derive/tableaux.py            # verify, then rewrite hb_rk_tableaux.h
    python3 derive/tableaux.py --check    # verify, and fail if the committed header is stale

Rational tableaux (dopri5, vern65) are checked exactly; decimal ones (tsit5, dop853) to the
tolerance their published digits allow (TOL below).  Only the Python standard library is used.

Sources (coefficients checked here, not trusted):
  dopri5: Dormand & Prince (1980); dense output of Shampine (1986) as in Hairer's DOPRI5.
  tsit5:  Tsitouras (2011), Comput. Math. Appl. 62, 770-775, incl. its interpolant.
  vern65: Verner's "most efficient" RK6(5)9 pair (RKV65.IIIXb.Efficient, Verner 2010,
          Numer. Algorithms 53, 383-396) with its 6th-order interpolant (3 extra stages).
  dop853: Hairer, Norsett & Wanner, Solving ODEs I (2nd ed.), DOP853 with 7th-order dense
          output (3 extra stages).
"""
import sys
import textwrap
from decimal import Decimal, getcontext
from fractions import Fraction as F
from pathlib import Path

if __package__ in (None, ""):  # run as a script (python3 derive/tableaux.py): the repository root
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from derive.outfile import write_or_check  # noqa: E402

getcontext().prec = 120

HERE = Path(__file__).resolve().parent
HEADER = HERE.parent / "generated" / "hb_rk_tableaux.h"
MAX_STAGES = 16
MAX_DENSE_DEGREE = 8  # hb_rk_method.h, HB_RK_MAX_DENSE_DEGREE (hb_rk_inline.h's pbuf)


def q(s):
    """Exact value of a rational 'p/q' or a decimal string."""
    s = str(s).strip()
    if "/" in s:
        n, d = s.split("/")
        return F(int(n), int(d))
    return F(Decimal(s))


# --------------------------------------------------------------------------- rooted trees
def trees_upto(p):
    """Rooted trees as sorted tuples of subtrees, grouped by order 1..p."""
    by_order = {1: [()]}
    for n in range(2, p + 1):
        out = set()

        def parts(remaining, min_key, acc):
            # multisets of trees whose orders sum to `remaining`, in canonical order
            if remaining == 0:
                out.add(tuple(sorted(acc)))
                return
            for m in range(1, remaining + 1):
                for t in by_order[m]:
                    key = (m, t)
                    if min_key is not None and key < min_key:
                        continue
                    parts(remaining - m, key, acc + [t])

        parts(n - 1, None, [])
        by_order[n] = sorted(out)
    return by_order


def order_of(t):
    return 1 + sum(order_of(u) for u in t)


def gamma(t):
    g = order_of(t)
    for u in t:
        g *= gamma(u)
    return g


class Checker:
    def __init__(self, c, a, s):
        self.c, self.a, self.s = c, a, s
        self.memo = {}

    def phi(self, t):
        """Elementary weight vector Phi_i(t) (stage values of the elementary differential)."""
        if t in self.memo:
            return self.memo[t]
        v = [F(1)] * self.s
        for u in t:
            pu = self.phi(u)
            au = [sum((self.a.get((i, j), 0) * pu[j] for j in range(i)), F(0)) for i in range(self.s)]
            v = [v[i] * au[i] for i in range(self.s)]
        self.memo[t] = v
        return v


def check_method(m, trees):
    """Returns a list of (what, worst residual) and raises if any exceeds the tolerance."""
    s = m["stages_dense"]
    c, a, tol = m["c"], m["a"], m["tol"]
    report = []
    worst = max((abs(c[i] - sum((a.get((i, j), 0) for j in range(i)), F(0))) for i in range(s)), default=0)
    report.append(("row sums c_i = sum_j a_ij", worst))
    ch = Checker(c, a, s)

    def weights(w, p, name):
        worst = F(0)
        for n in range(1, p + 1):
            for t in trees[n]:
                ph = ch.phi(t)
                r = sum((w[i] * ph[i] for i in range(len(w))), F(0)) - F(1, gamma(t))
                worst = max(worst, abs(r))
        report.append((f"{name}: {sum(len(trees[n]) for n in range(1, p + 1))} conditions to order {p}", worst))
        if p + 1 in trees:  # show that the order is not higher than claimed
            dev = max(abs(sum((w[i] * ch.phi(t)[i] for i in range(len(w))), F(0)) - F(1, gamma(t)))
                      for t in trees[p + 1])
            report.append((f"{name}: largest order-{p + 1} residual (must be > 0)", -dev))

    weights(m["b"], m["order"], "b")
    weights(m["bhat"], m["order_emb"], "bhat")
    if m.get("b3") is not None:
        weights(m["b3"], 3, "b3 (3rd-order estimator)")
    # dense output: sum_i b_i(theta) Phi_i(t) = theta^|t| / gamma(t), coefficient by coefficient
    r = m["dense"]  # r[i][k-1], k = 1..deg
    deg = m["dense_degree"]
    worst = F(0)
    for n in range(1, m["order_dense"] + 1):
        for t in trees[n]:
            ph = ch.phi(t)
            for k in range(1, deg + 1):
                lhs = sum((r[i][k - 1] * ph[i] for i in range(s)), F(0))
                rhs = F(1, gamma(t)) if k == n else F(0)
                worst = max(worst, abs(lhs - rhs))
    report.append((f"dense b_i(theta): order {m['order_dense']}", worst))
    worst = max(abs(sum(r[i], F(0)) - (m["b"][i] if i < len(m["b"]) else 0)) for i in range(s))
    report.append(("dense b_i(1) = b_i", worst))
    for what, v in report:
        if v < 0:
            if -v <= tol:
                raise SystemExit(f"{m['name']}: {what}: {float(-v):.3e} (order higher than claimed?)")
        elif v > tol:
            raise SystemExit(f"{m['name']}: {what}: residual {float(v):.3e} > {float(tol):.1e}")
    return report


# --------------------------------------------------------------------------- helpers
def lower(rows):
    """rows[i] = {j: value} (0-based stage indices) -> dict (i, j) -> Fraction."""
    a = {}
    for i, row in rows.items():
        for j, v in row.items():
            a[(i, j)] = q(v)
    return a


def hairer_dense(s, nd, b, k_first, k_fsal, dcoef):
    """Polynomial weights b_i(theta) from Hairer's nested continuous extension

        y(theta) = y0 + theta (r1 + (1-theta)(r2 + theta (r3 + (1-theta)(r4 + theta (...)))))
        r1 = h sum b_i k_i, r2 = h k_first - r1, r3 = r1 - h k_fsal - r2, r4.. = h sum d_i k_i

    as used by DOPRI5 (contd5) and DOP853 (contd8).  Returns r[i][k-1], k = 1..deg.
    """
    # each r_m is a vector over stages (coefficient of h k_i)
    r1 = [b[i] if i < len(b) else F(0) for i in range(s)]
    r2 = [(F(1) if i == k_first else F(0)) - r1[i] for i in range(s)]
    r3 = [r1[i] - (F(1) if i == k_fsal else F(0)) - r2[i] for i in range(s)]
    rs = [r1, r2, r3] + [[d.get(i, F(0)) for i in range(s)] for d in dcoef]
    # build the polynomial inside-out; factors alternate theta, (1-theta), theta, ...
    # poly as list of coefficients in theta (index = power), per stage
    def mul(p, f):  # f: 't' or '1-t'
        out = [F(0)] * (len(p) + 1)
        for k, v in enumerate(p):
            if f == "t":
                out[k + 1] += v
            else:
                out[k] += v
                out[k + 1] -= v
        return out

    deg = len(rs)
    res = []
    for i in range(s):
        p = [rs[-1][i]]
        for m in range(len(rs) - 2, -1, -1):
            # p <- r_m + factor_{m+1} * p, with factor (1-theta) for odd m+1, theta for even
            p = mul(p, "1-t" if (m + 1) % 2 == 1 else "t")
            p[0] += rs[m][i]
        p = mul(p, "t")  # outer theta
        assert p[0] == 0 and len(p) == deg + 1
        res.append(p[1:])
    return res, deg


# --------------------------------------------------------------------------- dopri5
def dopri5():
    c = [q(x) for x in ["0", "1/5", "3/10", "4/5", "8/9", "1", "1"]]
    b = [q(x) for x in ["35/384", "0", "500/1113", "125/192", "-2187/6784", "11/84", "0"]]
    bhat = [q(x) for x in ["5179/57600", "0", "7571/16695", "393/640", "-92097/339200",
                           "187/2100", "1/40"]]
    a = lower({
        1: {0: "1/5"},
        2: {0: "3/40", 1: "9/40"},
        3: {0: "44/45", 1: "-56/15", 2: "32/9"},
        4: {0: "19372/6561", 1: "-25360/2187", 2: "64448/6561", 3: "-212/729"},
        5: {0: "9017/3168", 1: "-355/33", 2: "46732/5247", 3: "49/176", 4: "-5103/18656"},
    })
    for j in range(6):
        if b[j]:
            a[(6, j)] = b[j]
    d = {0: q("-12715105075/11282082432"), 2: q("87487479700/32700410799"),
         3: q("-10690763975/1880347072"), 4: q("701980252875/199316789632"),
         5: q("-1453857185/822651844"), 6: q("69997945/29380423")}
    dense, deg = hairer_dense(7, 7, b, 0, 6, [d])
    return dict(why="GSL has no Dormand-Prince 5(4): its rkf45 and rkck are not FSAL (6 new stages each step, no reuse) and have no continuous extension; DP5 costs 6 RHS per step and carries Shampine's 4th-order dense output for locating R_min between steps.",
                name="dopri5", title="Dormand-Prince 5(4)", order=5, order_emb=4, order_dense=4,
                err_order=4, stages=7, stages_dense=7, c=c, a=a, b=b, bhat=bhat, b3=None,
                dense=dense, dense_degree=deg, tol=F(0), beta="0.04", facmin="0.2",
                facmax="10.0")


# --------------------------------------------------------------------------- tsit5
def tsit5():
    c = [q(x) for x in ["0", "0.161", "0.327", "0.9",
                        ".9800255409045096857298102862870245954942137979563024768854764293221195950761080302604",
                        "1", "1"]]
    a = lower({
        1: {0: "0.161"},
        2: {0: "-.8480655492356988544426874250230774675121177393430391537369234245294192976164141156943e-2",
            1: ".3354806554923569885444268742502307746751211773934303915373692342452941929761641411569"},
        3: {0: "2.897153057105493432130432594192938764924887287701866490314866693455023795137503079289",
            1: "-6.359448489975074843148159912383825625952700647415626703305928850207288721235210244366",
            2: "4.362295432869581411017727318190886861027813359713760212991062156752264926097707165077"},
        4: {0: "5.325864828439256604428877920840511317836476253097040101202360397727981648835607691791",
            1: "-11.74888356406282787774717033978577296188744178259862899288666928009020615663593781589",
            2: "7.495539342889836208304604784564358155658679161518186721010132816213648793440552049753",
            3: "-.9249506636175524925650207933207191611349983406029535244034750452930469056411389539635e-1"},
        5: {0: "5.861455442946420028659251486982647890394337666164814434818157239052507339770711679748",
            1: "-12.92096931784710929170611868178335939541780751955743459166312250439928519268343184452",
            2: "8.159367898576158643180400794539253485181918321135053305748355423955009222648673734986",
            3: "-.7158497328140099722453054252582973869127213147363544882721139659546372402303777878835e-1",
            4: "-.2826905039406838290900305721271224146717633626879770007617876201276764571291579142206e-1"},
        6: {0: ".9646076681806522951816731316512876333711995238157997181903319145764851595234062815396e-1",
            1: "0.01",
            2: ".4798896504144995747752495322905965199130404621990332488332634944254542060153074523509",
            3: "1.379008574103741893192274821856872770756462643091360525934940067397245698027561293331",
            4: "-3.290069515436080679901047585711363850115683290894936158531296799594813811049925401677",
            5: "2.324710524099773982415355918398765796109060233222962411944060046314465391054716027841"},
    })
    b = [a.get((6, j), F(0)) for j in range(7)]
    bhat = [q(x) for x in [
        ".9468075576583945807478876255758922856117527357724631226139574065785592789071067303271e-1",
        ".9183565540343253096776363936645313759813746240984095238905939532922955247253608687270e-2",
        ".4877705284247615707855642599631228241516691959761363774365216240304071651579571959813",
        "1.234297566930478985655109673884237654035539930748192848315425833500484878378061439761",
        "-2.707712349983525454881109975059321670689605166938197378763992255714444407154902012702",
        "1.866628418170587035753719399566211498666255505244122593996591602841258328965767580089",
        "1/66"]]
    # interpolant b_i(theta) = sum_k r_ik theta^k (Tsitouras 2011, expanded)
    r = [["0.999999999999999974283372471559910888475488471328",
          "-2.763706197274825911336735930481400260916070804192",
          "2.91325546182191274375068099306808", "-1.0530884977290216"],
         ["0", "0.13169999999999999727", "-0.22339999999999999818", "0.1017"],
         ["0", "3.93029623689475152850687446709813398", "-5.94103387213150473470249202589458001",
          "2.490627285651252793"],
         ["0", "-12.411077166933676983734381540685453484102414134010752",
          "30.3381886302823215981729903691836576", "-16.54810288924490272"],
         ["0", "37.50931341651103919496903965334519631242339792120440212",
          "-88.1789048947664011014276693541209817", "47.37952196281928122"],
         ["0", "-27.896526289197287805948263144598643896", "65.09189467479367152629021928716553658",
          "-34.87065786149660974"],
         ["0", "1.5", "-4", "2.5"]]
    dense = [[q(x) for x in row] for row in r]
    return dict(why='GSL lacks it; same 6 RHS per step and dense output as DP5 but with smaller principal error coefficients (Tsitouras 2011), so it usually needs fewer steps at equal error.',
                name="tsit5", title="Tsitouras 5(4)", order=5, order_emb=4, order_dense=4,
                err_order=4, stages=7, stages_dense=7, c=c, a=a, b=b, bhat=bhat, b3=None,
                dense=dense, dense_degree=4, tol=F(1, 10**14), beta="0.04", facmin="0.2",
                facmax="10.0")


# --------------------------------------------------------------------------- vern65
def vern65():
    c = [q(x) for x in ["0", "3/50", "1439/15000", "1439/10000", "4973/10000", "389/400",
                        "1999/2000", "1", "1", "1/2", "207/250", "7/25"]]
    a = lower({
        1: {0: "3/50"},
        2: {0: "519479/27000000", 1: "2070721/27000000"},
        3: {0: "1439/40000", 2: "4317/40000"},
        4: {0: "109225017611/82828840000", 2: "-417627820623/82828840000",
            3: "43699198143/10353605000"},
        5: {0: "-8036815292643907349452552172369/191934985946683241245914401600",
            2: "246134619571490020064824665/1543816496655405117602368",
            3: "-13880495956885686234074067279/113663489566254201783474344",
            4: "755005057777788994734129/136485922925633667082436"},
        6: {0: "-1663299841566102097180506666498880934230261/30558424506156170307020957791311384232000",
            2: "130838124195285491799043628811093033/631862949514135618861563657970240",
            3: "-3287100453856023634160618787153901962873/20724314915376755629135711026851409200",
            4: "2771826790140332140865242520369241/396438716042723436917079980147600",
            5: "-1799166916139193/96743806114007800"},
        7: {0: "-832144750039369683895428386437986853923637763/15222974550069600748763651844667619945204887",
            2: "818622075710363565982285196611368750/3936576237903728151856072395343129",
            3: "-9818985165491658464841194581385463434793741875/61642597962658994069869370923196463581866011",
            4: "31796692141848558720425711042548134769375/4530254033500045975557858016006308628092",
            5: "-14064542118843830075/766928748264306853644",
            6: "-1424670304836288125/2782839104764768088217"},
        8: {0: "382735282417/11129397249634", 3: "5535620703125000/21434089949505429",
            4: "13867056347656250/32943296570459319", 5: "626271188750/142160006043",
            6: "-51160788125000/289890548217", 7: "163193540017/946795234"},
        # extra stages for the continuous extension
        9: {0: "35289331988986254405692535758830683/2135620454874580332949729350544993288",
            3: "313937014583068512255490687992212890625/1028247080705354654473994781524199691557",
            4: "1309307687253621245836726130885318359375/6321490412177191231557635904400612215708",
            5: "-35295844079877524186147726060781875/27279088881521314684841470427640876",
            6: "794353492803973228770716697389421875/13906777037439977359946774228636361",
            7: "-15228408956329265381787438679500067/272520859345009876882656783678732",
            8: "28587810357600962662801/1151340224617184234295192"},
        10: {0: "2486392061981208591025761263164027224438868971/65173964076983042387381877152862343994140625000",
             3: "2330654500023704838558579323179918419669/9313832252765893609365894760182968220625",
             4: "5283259505481013273874688940942473187741/16258977397575080328080339260289640472500",
             5: "9989685106081485386057729811605187743723/5481427003263510055949691042076757812500",
             6: "-65815640423883764662985178413751186161/971969007022721623945108012714453125",
             7: "183066350554023250298437927498791289370414247/2772225538584491748887703284492309570312500",
             8: "-426178927623072052719640507155669/11712038417736656029207275390625000",
             9: "3248339841/30517578125"},
        11: {0: "4676747786898097735038451956075910033997933945857/41838231186922043164464169766109251031526972656250",
             3: "1320032412954312695441306548681592444623240/51248457773784347881352490499724836575577977",
             4: "2087002134582726310861746540254017903014374710/551367099344274428347227263044005314054687829",
             5: "3432932836484348829479408524345545011748570706/37176735450871998946806722732624135633015625",
             6: "-2316434358511265475362584844804601519943610264/606481922490173339581866127622363581143375",
             7: "82514605285282414051716141603447021470923168793/22107104196177512751528507591142367597656250",
             8: "-7560161019374651900153317984708038834/7028170531590816328729091157353515625",
             9: "-21655450552377696842870155771710589332/6701278878958685336695179940732421875",
             10: "-3194830887993202085244614477336220/678662636676110315314332975245759"},
    })
    b = [a.get((8, j), F(0)) for j in range(9)]
    bhat = [q(x) for x in ["124310637869885675646798613/2890072468789466426596827670", "0", "0",
                           "265863151737164990361330921875/1113197271463372303940319369579",
                           "3075493557174030806536302953125/6843749922042323876546949699876",
                           "67798000008733879813263055/29532792147666737550036372",
                           "-1099436585155390846238326375/15055706496446408859196167",
                           "26171252653086373181571802/368794478890732346033505", "1/30"]]
    rr = {
        0: ["1", "-940811006205413129/120948724610397495", "88342864458754360181/3265615564480732365",
            "-99667000922033025307/2177077042987154910", "7995049273203130972/217707704298715491",
            "-7303903485456272500/653123112896146473"],
        3: ["0", "2214248281250000/133130993475189", "-49918013252500000000/578720428636646583",
            "1440368506953125000/8387252588936907", "-28873797587500000000/192906809545548861",
            "27678103515625000000/578720428636646583"],
        4: ["0", "893038428789062500/32943296570459319", "-125047567320625000000/889469007402401613",
            "82988785418183593750/296489669134133871", "-72330565909375000000/296489669134133871",
            "69335281738281250000/889469007402401613"],
        5: ["0", "40331864555500/142160006043", "-5647463071672000/3838320163161",
            "3747982556193250/1279440054387", "-3266630520520000/1279440054387",
            "3131355943750000/3838320163161"],
        6: ["0", "-143250206750000/12603936879", "461347522996000000/7827044801859",
            "-13312037070125000/113435431911", "266854670860000000/2609014933953",
            "-255803940625000000/7827044801859"],
        7: ["0", "3753451420391/338141155", "-3679035166143248/63908678295",
            "4883240297928691/42605785530", "-425608752364336/4260578553",
            "407983850042500/12781735659"],
        8: ["0", "-69713/23220", "4685161/313470", "-135239/4860", "228046/10449", "-186250/31347"],
        9: ["0", "-132664/6765", "17011336/182655", "-10067296/60885", "1579832/12177",
            "-1385000/36531"],
        10: ["0", "-2734375000/149990751", "391796875000/4049750277", "-6250000000/31393413",
             "244140625000/1349916759", "-244140625000/4049750277"],
        11: ["0", "-15453125/1139292", "1393796875/15380442", "-2092203125/10253628",
             "488281250/2563407", "-488281250/7690221"],
    }
    dense = [[q(x) for x in rr[i]] if i in rr else [F(0)] * 6 for i in range(12)]
    return dict(why="GSL has no 6(5) pair at all; the paper (Gaudron et al. 2015) used Verner's 1978 RK5/6 family, and this is Verner's later optimised 9-stage FSAL pair (8 RHS per step) with a 6th-order interpolant (3 extra stages, evaluated only when dense output is asked for).",
                name="vern65", title="Verner 6(5) 'most efficient'", order=6, order_emb=5,
                order_dense=6, err_order=5, stages=9, stages_dense=12, c=c, a=a, b=b, bhat=bhat,
                b3=None, dense=dense, dense_degree=6, tol=F(0), beta="0.033", facmin="0.2",
                facmax="10.0")


# --------------------------------------------------------------------------- dop853
def dop853():
    # stage numbering of Hairer (1-based): 1..12 the step, 13 = f(t+h, y1) (FSAL), 14..16 dense
    cc = {2: "0.526001519587677318785587544488e-01", 3: "0.789002279381515978178381316732e-01",
          4: "0.118350341907227396726757197510e+00", 5: "0.281649658092772603273242802490e+00",
          6: "0.333333333333333333333333333333e+00", 7: "0.25e+00",
          8: "0.307692307692307692307692307692e+00", 9: "0.651282051282051282051282051282e+00",
          10: "0.6e+00", 11: "0.857142857142857142857142857142e+00", 12: "1", 13: "1",
          14: "0.1e+00", 15: "0.2e+00", 16: "0.777777777777777777777777777778e+00"}
    c = [F(0)] + [q(cc[i]) for i in range(2, 17)]
    A = {
        2: {1: "5.26001519587677318785587544488e-2"},
        3: {1: "1.97250569845378994544595329183e-2", 2: "5.91751709536136983633785987549e-2"},
        4: {1: "2.95875854768068491816892993775e-2", 3: "8.87627564304205475450678981324e-2"},
        5: {1: "2.41365134159266685502369798665e-1", 3: "-8.84549479328286085344864962717e-1",
            4: "9.24834003261792003115737966543e-1"},
        6: {1: "3.7037037037037037037037037037e-2", 4: "1.70828608729473871279604482173e-1",
            5: "1.25467687566822425016691814123e-1"},
        7: {1: "3.7109375e-2", 4: "1.70252211019544039314978060272e-1",
            5: "6.02165389804559606850219397283e-2", 6: "-1.7578125e-2"},
        8: {1: "3.70920001185047927108779319836e-2", 4: "1.70383925712239993810214054705e-1",
            5: "1.07262030446373284651809199168e-1", 6: "-1.53194377486244017527936158236e-2",
            7: "8.27378916381402288758473766002e-3"},
        9: {1: "6.24110958716075717114429577812e-1", 4: "-3.36089262944694129406857109825e0",
            5: "-8.68219346841726006818189891453e-1", 6: "2.75920996994467083049415600797e1",
            7: "2.01540675504778934086186788979e1", 8: "-4.34898841810699588477366255144e1"},
        10: {1: "4.77662536438264365890433908527e-1", 4: "-2.48811461997166764192642586468e0",
             5: "-5.90290826836842996371446475743e-1", 6: "2.12300514481811942347288949897e1",
             7: "1.52792336328824235832596922938e1", 8: "-3.32882109689848629194453265587e1",
             9: "-2.03312017085086261358222928593e-2"},
        11: {1: "-9.3714243008598732571704021658e-1", 4: "5.18637242884406370830023853209e0",
             5: "1.09143734899672957818500254654e0", 6: "-8.14978701074692612513997267357e0",
             7: "-1.85200656599969598641566180701e1", 8: "2.27394870993505042818970056734e1",
             9: "2.49360555267965238987089396762e0", 10: "-3.0467644718982195003823669022e0"},
        12: {1: "2.27331014751653820792359768449e0", 4: "-1.05344954667372501984066689879e1",
             5: "-2.00087205822486249909675718444e0", 6: "-1.79589318631187989172765950534e1",
             7: "2.79488845294199600508499808837e1", 8: "-2.85899827713502369474065508674e0",
             9: "-8.87285693353062954433549289258e0", 10: "1.23605671757943030647266201528e1",
             11: "6.43392746015763530355970484046e-1"},
        14: {1: "5.61675022830479523392909219681e-2", 7: "2.53500210216624811088794765333e-1",
             8: "-2.46239037470802489917441475441e-1", 9: "-1.24191423263816360469010140626e-1",
             10: "1.5329179827876569731206322685e-1", 11: "8.20105229563468988491666602057e-3",
             12: "7.56789766054569976138603589584e-3", 13: "-8.298e-3"},
        15: {1: "3.18346481635021405060768473261e-2", 6: "2.83009096723667755288322961402e-2",
             7: "5.35419883074385676223797384372e-2", 8: "-5.49237485713909884646569340306e-2",
             11: "-1.08347328697249322858509316994e-4", 12: "3.82571090835658412954920192323e-4",
             13: "-3.40465008687404560802977114492e-4", 14: "1.41312443674632500278074618366e-1"},
        16: {1: "-4.28896301583791923408573538692e-1", 6: "-4.69762141536116384314449447206e0",
             7: "7.68342119606259904184240953878e0", 8: "4.06898981839711007970213554331e0",
             9: "3.56727187455281109270669543021e-1", 13: "-1.39902416515901462129418009734e-3",
             14: "2.9475147891527723389556272149e0", 15: "-9.15095847217987001081870187138e0"},
    }
    bb = {1: "5.42937341165687622380535766363e-2", 6: "4.45031289275240888144113950566e0",
          7: "1.89151789931450038304281599044e0", 8: "-5.8012039600105847814672114227e0",
          9: "3.1116436695781989440891606237e-1", 10: "-1.52160949662516078556178806805e-1",
          11: "2.01365400804030348374776537501e-1", 12: "4.47106157277725905176885569043e-2"}
    er = {1: "0.1312004499419488073250102996e-01", 6: "-0.1225156446376204440720569753e+01",
          7: "-0.4957589496572501915214079952e+00", 8: "0.1664377182454986536961530415e+01",
          9: "-0.3503288487499736816886487290e+00", 10: "0.3341791187130174790297318841e+00",
          11: "0.8192320648511571246570742613e-01", 12: "-0.2235530786388629525884427845e-01"}
    bhh = {1: "0.244094488188976377952755905512e+00", 9: "0.733846688281611857341361741547e+00",
           12: "0.220588235294117647058823529412e-01"}
    dd = [
        {1: "-0.84289382761090128651353491142e+01", 6: "0.56671495351937776962531783590e+00",
         7: "-0.30689499459498916912797304727e+01", 8: "0.23846676565120698287728149680e+01",
         9: "0.21170345824450282767155149946e+01", 10: "-0.87139158377797299206789907490e+00",
         11: "0.22404374302607882758541771650e+01", 12: "0.63157877876946881815570249290e+00",
         13: "-0.88990336451333310820698117400e-01", 14: "0.18148505520854727256656404962e+02",
         15: "-0.91946323924783554000451984436e+01", 16: "-0.44360363875948939664310572000e+01"},
        {1: "0.10427508642579134603413151009e+02", 6: "0.24228349177525818288430175319e+03",
         7: "0.16520045171727028198505394887e+03", 8: "-0.37454675472269020279518312152e+03",
         9: "-0.22113666853125306036270938578e+02", 10: "0.77334326684722638389603898808e+01",
         11: "-0.30674084731089398182061213626e+02", 12: "-0.93321305264302278729567221706e+01",
         13: "0.15697238121770843886131091075e+02", 14: "-0.31139403219565177677282850411e+02",
         15: "-0.93529243588444783865713862664e+01", 16: "0.35816841486394083752465898540e+02"},
        {1: "0.19985053242002433820987653617e+02", 6: "-0.38703730874935176555105901742e+03",
         7: "-0.18917813819516756882830838328e+03", 8: "0.52780815920542364900561016686e+03",
         9: "-0.11573902539959630126141871134e+02", 10: "0.68812326946963000169666922661e+01",
         11: "-0.10006050966910838403183860980e+01", 12: "0.77771377980534432092869265740e+00",
         13: "-0.27782057523535084065932004339e+01", 14: "-0.60196695231264120758267380846e+02",
         15: "0.84320405506677161018159903784e+02", 16: "0.11992291136182789328035130030e+02"},
        {1: "-0.25693933462703749003312586129e+02", 6: "-0.15418974869023643374053993627e+03",
         7: "-0.23152937917604549567536039109e+03", 8: "0.35763911791061412378285349910e+03",
         9: "0.93405324183624310003907691704e+02", 10: "-0.37458323136451633156875139351e+02",
         11: "0.10409964950896230045147246184e+03", 12: "0.29840293426660503123344363579e+02",
         13: "-0.43533456590011143754432175058e+02", 14: "0.96324553959188282948394950600e+02",
         15: "-0.39177261675615439165231486172e+02", 16: "-0.14972683625798562581422125276e+03"},
    ]
    a = {}
    for i, row in A.items():
        for j, v in row.items():
            a[(i - 1, j - 1)] = q(v)
    b = [q(bb[j]) if j in bb else F(0) for j in range(1, 14)]
    for j in range(12):
        if b[j]:
            a[(12, j)] = b[j]
    bhat = [b[j] - (q(er[j + 1]) if (j + 1) in er else 0) for j in range(13)]
    b3 = [q(bhh[j + 1]) if (j + 1) in bhh else F(0) for j in range(13)]
    dcoef = [{j - 1: q(v) for j, v in d.items()} for d in dd]
    dense, deg = hairer_dense(16, 16, b, 0, 12, dcoef)
    return dict(why="GSL's rk8pd is Prince-Dormand 8(7)13M: 13 RHS per step, no FSAL, no dense output; DOP853 needs 12 per step, controls the error with Hairer's combined 5th/3rd-order estimate, and has a 7th-order dense output (3 extra stages, lazily).",
                name="dop853", title="Dormand-Prince 8(5,3)", order=8, order_emb=5,
                order_dense=7, err_order=7, stages=13, stages_dense=16, c=c, a=a, b=b,
                bhat=bhat, b3=b3, dense=dense, dense_degree=deg, tol=F(1, 10**20), beta="0.025",
                facmin="0.333", facmax="6.0")


METHODS = [dopri5, tsit5, vern65, dop853]


# --------------------------------------------------------------------------- stability
def stability_real(m):
    """Real stability boundary x* of the propagated method: |R(-x)| <= 1 on [0, x*], where
    R(z) = 1 + sum_k z^k b^T A^(k-1) 1 is the stability polynomial (Hairer & Wanner II, IV.2).
    Its coefficients are exact; x* is found by a scan and bisection of R(-x)^2 - 1 in exact
    arithmetic, then rounded down to 3 decimals.  Used by the stiffness test of hb_rk_inline.h."""
    s = m["stages"]
    a = m["a"]
    v = [F(1)] * s  # A^(k-1) 1
    coef = [F(1)]
    for _ in range(s):
        coef.append(sum((m["b"][i] * v[i] for i in range(s)), F(0)))
        v = [sum((a.get((i, j), F(0)) * v[j] for j in range(i)), F(0)) for i in range(s)]

    def g(x):  # R(-x)^2 - 1
        r, p = F(0), F(1)
        for ck in coef:
            r += ck * p
            p *= -x
        return r * r - 1

    step = F(1, 100)
    x = step
    while g(x) <= 0:
        x += step
        assert x < 100, "no real stability boundary below 100"
    lo, hi = x - step, x
    for _ in range(40):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if g(mid) <= 0 else (lo, mid)
    return F(int(lo * 1000), 1000)


# --------------------------------------------------------------------------- emitter
def dbl(x):
    v = float(x)
    return "0.0" if v == 0 else repr(v)


def arr(vals, per_line=3):
    out, line = [], []
    for v in vals:
        line.append(dbl(v))
        if len(line) == per_line:
            out.append("    " + ", ".join(line) + ",")
            line = []
    if line:
        out.append("    " + ", ".join(line) + ",")
    return "\n".join(out)


def emit(methods, reports):
    L = ["/* hb_rk_tableaux.h — Runge–Kutta tableaux as correctly rounded doubles.",
         " *",
         " * GENERATED by derive/tableaux.py from the exact coefficients held there; do not edit.",
         " * Regenerate: python3 derive/tableaux.py   (check: python3 derive/tableaux.py --check)",
         " *",
         " * Verified by the generator (largest residual over all rooted trees):"]
    for m, rep in zip(methods, reports):
        L.append(f" *   {m['name']}:")
        for what, v in rep:
            if v < 0:
                L.append(f" *     {what}: {float(-v):.1e}")
            else:
                L.append(f" *     {what}: {'0 (exact)' if v == 0 else f'{float(v):.1e}'}")
    L += [" */", "/* clang-format off */", "#ifndef HB_RK_TABLEAUX_H", "#define HB_RK_TABLEAUX_H", "",
          '#include "hb_rk_method.h"', ""]
    for m in methods:
        n, s, sd, deg = m["name"], m["stages"], m["stages_dense"], m["dense_degree"]
        assert sd <= MAX_STAGES and deg <= MAX_DENSE_DEGREE
        L.append(f"/* {m['title']}: order {m['order']}, embedded {m['order_emb']}, "
                 f"dense output {m['order_dense']}; {s} stages ({s - 1} new per step, FSAL)"
                 + (f", {sd - s} extra for dense output" if sd > s else "") + " */")
        why = textwrap.wrap("Why hand-written rather than taken from GSL: " + m["why"] +
                            " (Measured gain: hb_rk.h.)", 92)
        L.append("/* " + "\n * ".join(why) + " */")
        L.append(f"static const double hb_rk_{n}_c[{sd}] = {{\n{arr(m['c'])}\n}};")
        flat = [m["a"].get((i, j), F(0)) for i in range(sd) for j in range(sd)]
        L.append(f"static const double hb_rk_{n}_a[{sd * sd}] = {{ /* row-major, strictly lower */")
        for i in range(sd):
            L.append(f"    /* row {i + 1} */")
            L.append(arr(flat[i * sd:(i + 1) * sd], 4 if sd > 8 else sd))
        L.append("};")
        L.append(f"static const double hb_rk_{n}_b[{s}] = {{\n{arr(m['b'])}\n}};")
        L.append(f"static const double hb_rk_{n}_bhat[{s}] = {{\n{arr(m['bhat'])}\n}};")
        e = [m["b"][i] - m["bhat"][i] for i in range(s)]
        L.append(f"static const double hb_rk_{n}_e[{s}] = {{ /* b - bhat, exact then rounded */\n"
                 f"{arr(e)}\n}};")
        if m["b3"] is not None:
            e3 = [m["b"][i] - m["b3"][i] for i in range(s)]
            L.append(f"static const double hb_rk_{n}_e3[{s}] = {{ /* b - b3 (3rd-order estimator) */\n"
                     f"{arr(e3)}\n}};")
        L.append(f"static const double hb_rk_{n}_dense[{sd * deg}] = {{ "
                 f"/* b_i(theta) = sum_k d[i*{deg}+k-1] theta^k */")
        for i in range(sd):
            L.append(arr(m["dense"][i], deg))
        L.append("};")
        e3 = f"hb_rk_{n}_e3" if m["b3"] is not None else "0"
        L.append(f"static const hb_rk_method hb_rk_method_{n} = {{\n"
                 f"    \"{n}\", {m['order']}, {m['order_emb']}, {m['order_dense']}, "
                 f"{m['err_order']}, {s}, {sd}, {deg},\n"
                 f"    hb_rk_{n}_c, hb_rk_{n}_a, hb_rk_{n}_b, hb_rk_{n}_bhat, hb_rk_{n}_e, {e3},\n"
                 f"    hb_rk_{n}_dense, {m['beta']}, {m['facmin']}, {m['facmax']},\n"
                 f"    {float(m['stab_real'])!r}}};")
        L.append("")
    L.append("#endif /* HB_RK_TABLEAUX_H */")
    L.append("/* clang-format on */")
    return "\n".join(L) + "\n"


def main(argv):
    trees = trees_upto(9)
    methods, reports = [], []
    for mk in METHODS:
        m = mk()
        rep = check_method(m, trees)
        # the stiffness test (hb_rk_inline.h) compares f at the two states of time t + h:
        # stage s-1 and the FSAL stage s; it needs c_{s-1} = 1
        assert m["c"][m["stages"] - 2] == 1, f"{m['name']}: c_(s-1) must be 1"
        m["stab_real"] = stability_real(m)
        rep.append(("real stability boundary x* (|R(-x)| <= 1 on [0, x*])", m["stab_real"]))
        methods.append(m)
        reports.append(rep)
        for what, v in rep:
            shown = f"{float(-v):.2e} (nonzero: order not higher)" if v < 0 else f"{float(v):.2e}"
            print(f"{m['name']:7s} {what}: {shown}")
    text = emit(methods, reports)
    return write_or_check(HEADER, text, "--check" in argv, "python3 derive/tableaux.py")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
