<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>Options</name>
    <message>
        <location filename="../core/project/options_json.cc" line="+11"/>
        <source>Objects</source>
        <translation>目标</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Objects are</source>
        <translation>目标</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whether the animals look darker than the background (backlit flies) or brighter (birds lit against a dark sky).</source>
        <translation>动物看起来比背景暗（背光下的果蝇）还是比背景亮（暗色天空下被照亮的鸟）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>darker than the background</source>
        <translation>比背景暗</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>brighter than the background</source>
        <translation>比背景亮</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Smallest blob (px)</source>
        <translation>最小斑点（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blobs with fewer pixels are dropped as noise.</source>
        <translation>像素更少的斑点作为噪声丢弃。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Largest blob (px)</source>
        <translation>最大斑点（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blobs with more pixels are dropped (shadows, the edge of the tank).</source>
        <translation>像素更多的斑点将被丢弃（阴影、容器边缘）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Opening radius (px)</source>
        <translation>开运算半径（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Erodes then dilates the foreground by this radius to remove specks and thin bridges between animals; 0 = off.</source>
        <translation>以此半径先腐蚀后膨胀前景，以去除斑点噪声和动物之间的细连接；0 = 关闭。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Background and threshold</source>
        <translation>背景与阈值</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Background frames</source>
        <translation>背景帧数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many frames, spread over the whole recording, make the median background image. More frames remove slow animals better but take longer.</source>
        <translation>从整段录像中均匀抽取多少帧来计算中值背景图像。帧数越多越能去除移动缓慢的动物，但耗时更长。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Threshold</source>
        <translation>阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Automatic: a multiple of the image noise, measured per camera. Absolute: a fixed difference from the background in grey levels.</source>
        <translation>自动：图像噪声的倍数，按相机分别测量。绝对：与背景的固定灰度差。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>automatic, from the image noise</source>
        <translation>自动，依据图像噪声</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>absolute, in grey levels</source>
        <translation>绝对，以灰度级计</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Noise factor</source>
        <translation>噪声系数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The automatic threshold is this many times the noise level. Raise it when noise is detected as animals, lower it when faint animals are missed.</source>
        <translation>自动阈值为噪声水平的此倍数。噪声被误检为动物时调高，暗淡的动物被漏检时调低。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Absolute threshold (grey levels)</source>
        <translation>绝对阈值（灰度级）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A pixel is foreground when it differs from the background by at least this much (0..255 for 8-bit images, 0..65535 for 16-bit).</source>
        <translation>像素与背景的差值至少为此值时视为前景（8 位图像为 0..255，16 位为 0..65535）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Touching animals</source>
        <translation>相互接触的动物</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mark merged blobs</source>
        <translation>标记合并斑点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Marks blobs much larger than usual as two or more animals seen as one, so the reconstruction may give them to several tracks.</source>
        <translation>将明显大于常规的斑点标记为被视作一个的两只或多只动物，以便重建时可将其分配给多条轨迹。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Merged when area is x typical</source>
        <translation>面积达到典型值的倍数时视为合并</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A blob is marked merged when its area is at least this many times the typical blob area.</source>
        <translation>斑点面积至少为典型斑点面积的此倍数时标记为合并。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Typical blob area (px)</source>
        <translation>典型斑点面积（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The area of one animal&apos;s blob; 0 = the median of all blobs of the camera.</source>
        <translation>单只动物斑点的面积；0 = 该相机所有斑点面积的中位数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frames</source>
        <translation>帧</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>First frame</source>
        <translation>起始帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first frame to detect in, counted from 0.</source>
        <translation>开始检测的帧，从 0 开始计数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Last frame</source>
        <translation>结束帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The last frame to detect in, included; -1 = the end of the recording.</source>
        <translation>检测的最后一帧（含）；-1 = 录像末尾。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Unreadable frames</source>
        <translation>无法读取的帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What a frame that cannot be read (a corrupt image, a video that ends early) does: stop the run with an error naming the file and the frame, or skip it (no detections in that camera&apos;s frame) and list it when the run ends.</source>
        <translation>无法读取的帧（损坏的图像、提前结束的视频）如何处理：停止运行并给出指明文件和帧的错误，或者跳过它（该相机的这一帧没有检测结果），并在运行结束时列出。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>stop with an error</source>
        <translation>报错并停止</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skip with a warning</source>
        <translation>跳过并给出警告</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+404"/>
        <location line="+8"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location line="-93"/>
        <source>Checks after the run</source>
        <translation>运行后的检查</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Objects expected in view</source>
        <translation>视野中预计的目标数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many animals you expect in view at once, so that too many or too few blobs are noticed; 0 = unknown (the reconstructed tracks stand in).</source>
        <translation>预计同时在视野中的动物数量，用于发现斑点过多或过少；0 = 未知（以重建的轨迹代替）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Blob count warning (x objects)</source>
        <translation>斑点数警告（× 目标数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when a camera sees this many times more blobs per frame than the animals expected or followed (or this many times fewer).</source>
        <translation>当某相机每帧看到的斑点数是预计或跟踪动物数的这么多倍（或这么多分之一）时警告。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Faint blob contrast (fraction)</source>
        <translation>微弱斑点对比度（比例）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A blob is faint when its contrast is below this fraction of the camera&apos;s bright blobs; many faint blobs point to noise or compression artefacts.</source>
        <translation>对比度低于该相机明亮斑点的此比例时，斑点视为微弱；大量微弱斑点通常意味着噪声或压缩伪影。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Blob count jump (fraction)</source>
        <translation>斑点数跳变（比例）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A frame&apos;s blob count jumps when it differs by more than this fraction from the frames around it (flicker, dropped frames).</source>
        <translation>一帧的斑点数与周围帧相差超过此比例时视为跳变（闪烁、丢帧）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Jumping frames warning (fraction)</source>
        <translation>跳变帧警告（比例）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when more than this fraction of a camera&apos;s frames have a jumping blob count.</source>
        <translation>当某相机超过此比例的帧出现斑点数跳变时警告。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Short track (points)</source>
        <translation>短轨迹（点数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tracks with fewer points than this are short.</source>
        <translation>点数少于此值的轨迹为短轨迹。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Short tracks warning (fraction)</source>
        <translation>短轨迹警告（比例）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when more than this fraction of the tracks are short: the motion gate may be too tight, or the frame rate too low.</source>
        <translation>当超过此比例的轨迹为短轨迹时警告：运动门限可能过窄，或帧率过低。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Epipolar candidates warning</source>
        <translation>极线候选警告</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when a blob has more than this many candidates in the other camera within the epipolar gate, on average: the gate may be too wide for the density.</source>
        <translation>当一个斑点在另一相机的极线门限内平均有超过此数量的候选时警告：门限对该密度可能过宽。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Unpaired blobs warning (fraction)</source>
        <translation>未配对斑点警告（比例）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when more than this fraction of the blobs have no partner within the epipolar gate: the calibration may not fit the images, or the gate is too tight.</source>
        <translation>当超过此比例的斑点在极线门限内没有配对时警告：标定可能与图像不符，或门限过窄。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Frames checked</source>
        <translation>检查的帧数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many frames the epipolar checks look at, spread over the recording.</source>
        <translation>极线检查所查看的帧数，分布在整个录像中。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Joint: the paper&apos;s method, which matches the two cameras and tracks in one step. The others are the baselines it is compared with, with their default settings: RT matches then tracks in 3D, TR tracks in each image then matches the tracks, TRS also cuts ambiguous 2D tracks and stitches the 3D pieces.</source>
        <translation>联合：论文中的方法，一步完成两台相机间的匹配与跟踪。其余为用于对比的基线方法（使用默认设置）：RT 先匹配再在三维中跟踪；TR 先在各图像中跟踪再匹配轨迹；TRS 还会切断有歧义的二维轨迹并拼接三维片段。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>joint matching and tracking</source>
        <translation>联合匹配与跟踪</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RT: reconstruct, then track</source>
        <translation>RT：先重建，后跟踪</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TR: track, then reconstruct</source>
        <translation>TR：先跟踪，后重建</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TRS: track, reconstruct, stitch</source>
        <translation>TRS：跟踪、重建、拼接</translation>
    </message>
    <message>
        <location line="-416"/>
        <source>Motion model</source>
        <translation>运动模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How an animal&apos;s next position is predicted. Smooth motion suits flying animals that keep their speed; nearest neighbour suits erratic motion. The image-plane models work when the calibration holds only the fundamental matrix.</source>
        <translation>如何预测动物的下一个位置。平滑运动适合保持速度的飞行动物；最近邻适合不规则运动。当标定只包含基础矩阵时可使用图像平面模型。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>smooth motion, 3D (SM)</source>
        <translation>平滑运动，三维 (SM)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nearest neighbour, 3D (NN)</source>
        <translation>最近邻，三维 (NN)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>smooth motion, image planes (IMSM)</source>
        <translation>平滑运动，图像平面 (IMSM)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nearest neighbour, image planes (IMNN)</source>
        <translation>最近邻，图像平面 (IMNN)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gates</source>
        <translation>门限</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Epipolar gate (px)</source>
        <translation>极线门限（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far (in pixels) a blob may lie from the epipolar line of a blob in the other camera and still be paired with it (eps_e). Raise it for a less accurate calibration.</source>
        <translation>斑点距另一相机中斑点的极线多远（像素）时仍可与之配对 (eps_e)。标定精度较低时应调高。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Motion gate</source>
        <translation>运动门限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far an animal may move from its predicted position between two frames (eps_k), in world units (3D models) or pixels (image models). 0 = automatic, from the typical distance between blobs of consecutive frames.</source>
        <translation>两帧之间动物可偏离其预测位置的最大距离 (eps_k)，单位为世界单位（三维模型）或像素（图像模型）。0 = 自动，依据相邻帧斑点间的典型距离。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Automatic motion gate ratio</source>
        <translation>自动运动门限倍率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The automatic motion gate is this many times the typical frame-to-frame distance (r_k, above 1).</source>
        <translation>自动运动门限为帧间典型距离的此倍数（r_k，大于 1）。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Estimation frames</source>
        <translation>估计帧数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frames read ahead to estimate the motion gate and the number of animals.</source>
        <translation>预先读取的帧数，用于估计运动门限和动物数量。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Appear/disappear penalty</source>
        <translation>出现/消失惩罚</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The cost of an animal appearing or vanishing, relative to the motion gate (eta / eps_k). Higher values keep tracks alive through short occlusions.</source>
        <translation>动物出现或消失的代价，相对于运动门限 (eta / eps_k)。值越高，轨迹越能在短暂遮挡中保持。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cost weights</source>
        <translation>代价权重</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Epipolar weight</source>
        <translation>极线权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of the stereo-matching error in the cost (alpha~).</source>
        <translation>代价中立体匹配误差的权重 (alpha~)。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Unmatched blob weight</source>
        <translation>未匹配斑点权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Penalty for a blob left without a partner in the other camera (beta1~).</source>
        <translation>斑点在另一相机中没有配对时的惩罚 (beta1~)。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Shared blob weight</source>
        <translation>共享斑点权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Penalty for a blob used by more than one animal (beta2~).</source>
        <translation>斑点被多只动物共用时的惩罚 (beta2~)。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Motion weight</source>
        <translation>运动权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of the motion prediction error in the cost (gamma~).</source>
        <translation>代价中运动预测误差的权重 (gamma~)。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Match cost scale</source>
        <translation>匹配代价尺度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale of the unmatched and shared blob penalties (phi_c).</source>
        <translation>未匹配与共享斑点惩罚的尺度 (phi_c)。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Animals (slots)</source>
        <translation>动物数（槽位）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many animals the search follows at most (N). 0 = estimated from the largest number of blobs seen in one image; it grows when needed.</source>
        <translation>搜索最多跟踪的动物数 (N)。0 = 根据单幅图像中出现的最多斑点数估计；需要时会自动增加。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Slot margin (relative)</source>
        <translation>槽位余量（相对）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extra slots on top of the estimate, as a fraction of it.</source>
        <translation>在估计值之上额外增加的槽位，按估计值的比例计。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Slot margin</source>
        <translation>槽位余量</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extra slots on top of the estimate.</source>
        <translation>在估计值之上额外增加的槽位。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Assignments per hypothesis</source>
        <translation>每个假设的分配数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many ways of continuing each hypothesis are tried per frame (K). More is slower and more thorough.</source>
        <translation>每帧为每个假设尝试的延续方式数 (K)。越多越慢，也越彻底。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Recompositions</source>
        <translation>重组数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many ways of starting new tracks from unmatched blobs are tried per assignment (K&apos;).</source>
        <translation>每次分配尝试用未匹配斑点开始新轨迹的方式数 (K&apos;)。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Hypotheses kept</source>
        <translation>保留假设数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many competing hypotheses are kept per frame (K~). More is slower and recovers better from mistakes.</source>
        <translation>每帧保留的竞争假设数 (K~)。越多越慢，但更能从错误中恢复。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Hypotheses at the first frame</source>
        <translation>首帧假设数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many left-right pairings are tried at the first frame.</source>
        <translation>首帧尝试的左右配对数。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Backward start (frames)</source>
        <translation>反向起始（帧）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first frame&apos;s left-right matches are chosen by solving this many frames backwards in time, so that the objects&apos; motion decides them and not only the epipolar lines. 0 = the paper&apos;s start (the best epipolar matches).</source>
        <translation>通过按时间倒序求解这么多帧来选择第一帧的左右匹配，使其由目标的运动而不仅由极线决定。0 = 论文中的起始方式（最佳极线匹配）。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Decision delay (frames)</source>
        <translation>决策延迟（帧）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A frame is decided at the latest this many frames later (L); earlier when all hypotheses agree. Longer delays fix more mistakes and use more memory.</source>
        <translation>每帧最迟在此帧数之后确定 (L)；所有假设一致时会更早确定。延迟越长，修正的错误越多，占用的内存也越多。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Refinement depth (frames)</source>
        <translation>细化深度（帧）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decided frames revisited for each new frame, to undo local mistakes (swapped blobs, switched identities, ghost tracks). 0 = the paper&apos;s plain search.</source>
        <translation>每个新帧都会重新检查的已决定帧数，用于纠正局部错误（斑点互换、身份互换、虚假轨迹）。0 = 论文中的普通搜索。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refinement hold (frames)</source>
        <translation>细化保留（帧）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frames kept after their last revisit before they are written, so that a short ghost track can still be removed whole. Longer uses more memory.</source>
        <translation>最后一次检查后、写出前仍保留的帧数，以便仍能整体删除短的虚假轨迹。越长占用内存越多。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Tracks out</source>
        <translation>输出轨迹</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Smooth 3D positions</source>
        <translation>平滑三维位置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reduces triangulation noise by smoothing each track&apos;s 3D positions as much as its own noise calls for (accurate tracks are left as they are). Image positions stay the blobs&apos;.</source>
        <translation>按每条轨迹自身噪声所需的程度平滑其三维位置，以减少三角测量噪声（精确的轨迹保持不变）。图像位置仍为斑点的位置。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Join gaps up to (frames)</source>
        <translation>连接间隙上限（帧）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joins a track that ends with one that starts at most this many frames later when both continue each other&apos;s motion; the missing frames are interpolated and flagged. -1 = never join (joins give more complete tracks, and a wrong join makes both pieces wrong).</source>
        <translation>当一条结束的轨迹与最多在此帧数之后开始的轨迹运动相互衔接时，将二者连接；缺失的帧会被插值并标记。-1 = 从不连接（连接使轨迹更完整，但错误的连接会使两段都出错）。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Join tolerance</source>
        <translation>连接容差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far the two pieces&apos; extrapolations may disagree per frame of the gap, relative to the motion threshold.</source>
        <translation>两段轨迹的外推在间隙的每一帧上允许相差多少，相对于运动阈值。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Join only tracks of at least (points)</source>
        <translation>仅连接至少有（点）的轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Short pieces are mostly ghosts and their velocity is unreliable.</source>
        <translation>短片段大多是虚假轨迹，其速度也不可靠。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Join may drop end points</source>
        <translation>连接时可丢弃端点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>When an animal is lost in one camera, its last point before the gap is often a wrong pairing. A join may drop this many points at each end and fill them like the gap.</source>
        <translation>当动物在一台相机中丢失时，缺口前的最后一个点常常是错误配对。连接时可在每一端丢弃这么多点，并像缺口一样填补它们。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Join only when unambiguous (ratio)</source>
        <translation>仅在无歧义时连接（比值）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A join is made only when it fits this many times better than any other track that could continue there.</source>
        <translation>仅当连接的匹配程度比任何其他可能在此延续的轨迹好这么多倍时才进行连接。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shared blobs</source>
        <translation>共享斑点</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Blobs shared by animals</source>
        <translation>动物共享的斑点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Which blobs may stand for two animals at once: any (the paper; penalized), only those the detector marked merged, or none.</source>
        <translation>哪些斑点可同时代表两只动物：任意斑点（论文做法，带惩罚）、仅检测器标记为合并的斑点，或都不可以。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>any blob, penalized</source>
        <translation>任意斑点，带惩罚</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>only merged blobs</source>
        <translation>仅合并斑点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Merged blob margin (px)</source>
        <translation>合并斑点余量（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A blob the detector marked merged lies up to this far from the animals it stands for: its pairings get this much more room on the epipolar line. 0 = as any blob.</source>
        <translation>检测器标记为合并的斑点与其代表的动物之间的距离最多为此值：其配对在极线上获得相应的额外余量。0 = 与普通斑点相同。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Sharing price</source>
        <translation>共享价格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steers the proposals towards one animal per blob; 0 = the paper&apos;s plain assignment.</source>
        <translation>引导候选方案趋向每个斑点一只动物；0 = 论文中的普通分配。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pricing rounds</source>
        <translation>定价轮数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How often the proposals are re-solved with raised prices for shared blobs.</source>
        <translation>以提高的共享斑点价格重新求解候选方案的次数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Performance</source>
        <translation>性能</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Threads</source>
        <translation>线程数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Worker threads; 0 = all cores. The result is the same for any number.</source>
        <translation>工作线程数；0 = 使用全部核心。线程数不影响结果。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationReportPage</name>
    <message>
        <location filename="../app/calibration_report_page.cc" line="+68"/>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How well the model fits the corners, per camera and per view, and how well it predicts views it was not fitted to.</source>
        <translation>模型对角点的拟合程度（按相机和视图），以及它对未参与拟合的视图的预测效果。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Reprojection error per view</source>
        <translation>各视图的重投影误差</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Use</source>
        <translation>使用情况</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left (px)</source>
        <translation>左（像素）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right (px)</source>
        <translation>右（像素）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stereo (px)</source>
        <translation>立体（像素）</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+196"/>
        <source>View</source>
        <translation>视图</translation>
    </message>
    <message>
        <location line="-184"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Use it in the current project</source>
        <translation>在当前项目中使用(&amp;U)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Chec&amp;k Scale...</source>
        <translation>检查尺度(&amp;K)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Click two points a known distance apart in both images and compare the measured distance with the true one.</source>
        <translation>在两幅图像中点击相距已知距离的两个点，并将测得的距离与真实距离进行比较。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save the rig as:</source>
        <translation>相机组保存为：</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Save Rig</source>
        <translation>保存相机组</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rig (*.yml *.yaml *.xml *.json)</source>
        <translation>相机组文件 (*.yml *.yaml *.xml *.json)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Calibrating...</source>
        <translation>正在标定...</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The calibration was cancelled. Go back to change the views or the options, and come here again to calibrate.</source>
        <translation>标定已取消。请返回修改视图或选项，然后再回到此页进行标定。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;The calibration failed.&lt;/b&gt;&lt;br&gt;%1</source>
        <translation>&lt;b&gt;标定失败。&lt;/b&gt;&lt;br&gt;%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Left camera</source>
        <translation>左相机</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>RMS %1 px over %2 views; focal length %3 px</source>
        <translation>RMS %1 像素（%2 个视图）；焦距 %3 像素</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right camera</source>
        <translation>右相机</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stereo pair</source>
        <translation>立体相机对</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS %1 px over %2 views; baseline %3 %4</source>
        <translation>RMS %1 像素（%2 个视图）；基线 %3 %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Held-out views</source>
        <translation>留出视图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 views, %2 corner pairs: epipolar distance mean %3 px, median %4 px, max %5 px; board length error mean %6 %, max %7 %</source>
        <translation>%1 个视图，%2 对角点：极线距离均值 %3 像素，中位数 %4 像素，最大 %5 像素；标定板长度误差均值 %6 %，最大 %7 %</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Note</source>
        <translation>注意</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Left</source>
        <translation>左相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right</source>
        <translation>右相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stereo</source>
        <translation>立体</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>RMS error (px)</source>
        <translation>RMS 误差（像素）</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>This rig does not fit the images of the open project, so it will not be used there: %1</source>
        <translation>此相机组与当前项目的图像不匹配，因此不会在项目中使用：%1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationSourcesPage</name>
    <message>
        <location filename="../app/calibration_sources_page.cc" line="+57"/>
        <source>Recordings and board</source>
        <translation>录像与标定板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Two synchronized videos or image folders of a calibration board, moved and tilted through the volume where the animals fly.</source>
        <translation>两段同步的视频或图像文件夹，拍摄标定板在动物飞行的空间内移动和倾斜的过程。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Left camera:</source>
        <translation>左相机(&amp;L)：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left Camera Recording</source>
        <translation>左相机录像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Right camera:</source>
        <translation>右相机(&amp;R)：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right Camera Recording</source>
        <translation>右相机录像</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Chessboard</source>
        <translation>棋盘格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circle grid</source>
        <translation>圆点阵列</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Asymmetric circle grid</source>
        <translation>非对称圆点阵列</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Pattern:</source>
        <translation>图案(&amp;P)：</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Inner corners per row and per column (for circle grids: circles). A chessboard of 10 × 7 squares has 9 × 6 inner corners.</source>
        <translation>每行和每列的内角点数（圆点阵列：圆点数）。10 × 7 个方格的棋盘格有 9 × 6 个内角点。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Board &amp;size:</source>
        <translation>标定板尺寸(&amp;S)：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The distance between neighbouring corners (or circle centres), measured on the printed board. It fixes the scale of the rig.</source>
        <translation>相邻角点（或圆心）之间的距离，在打印的标定板上测量。它决定相机组的尺度。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>S&amp;quare size:</source>
        <translation>方格尺寸(&amp;Q)：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Automatic (about 60 frames)</source>
        <translation>自动（约 60 帧）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Look at every k-th frame. Neighbouring video frames show nearly the same board pose and add little.</source>
        <translation>每 k 帧查看一帧。相邻视频帧中标定板的姿态几乎相同，增益很小。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use every &amp;k-th frame:</source>
        <translation>每 k 帧取一帧(&amp;K)：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The end</source>
        <translation>末尾</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Frames:</source>
        <translation>帧范围(&amp;F)：</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A video file or a folder of numbered images</source>
        <translation>视频文件或包含编号图像的文件夹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse</source>
        <translation>浏览</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Video File...</source>
        <translation>视频文件...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Videos (*.avi *.mp4 *.mkv *.mov);;All (*)</source>
        <translation>视频 (*.avi *.mp4 *.mkv *.mov);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image Folder...</source>
        <translation>图像文件夹...</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Check the board</source>
        <translation>请检查标定板</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Could not open the recording</source>
        <translation>无法打开录像</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationViewsPage</name>
    <message>
        <location filename="../app/calibration_views_page.cc" line="+60"/>
        <source>Views</source>
        <translation>视图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The frames where the board was found. Uncheck a view to leave it out; select one to see its corners, numbered from the red one.</source>
        <translation>找到标定板的帧。取消勾选某个视图即可将其排除；选中一个视图可查看其角点，从红色角点开始编号。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cancel Search</source>
        <translation>取消搜索</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Use</source>
        <translation>使用</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+1"/>
        <source>Select a view</source>
        <translation>请选择一个视图</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Calibration options</source>
        <translation>标定选项</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The left camera</source>
        <translation>左相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The board in the selected view</source>
        <translation>所选视图中的标定板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where the rig&apos;s origin and axes are: the left camera&apos;s centre and axes, or the first board corner of the selected view.</source>
        <translation>相机组的原点和坐标轴位置：左相机的中心和坐标轴，或所选视图中标定板的第一个角点。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;World frame:</source>
        <translation>世界坐标系(&amp;W)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The board&apos;s plane is the floor (z up toward the cameras)</source>
        <translation>标定板所在平面为地面（z 轴向上指向相机）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A view whose error is this many times the median is left out and the cameras are calibrated again.</source>
        <translation>误差达到中位数此倍数的视图将被排除，并重新标定相机。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Outlier factor:</source>
        <translation>离群系数(&amp;O)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Fewest views:</source>
        <translation>最少视图数(&amp;F)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit the third radial distortion term (wide-angle lenses)</source>
        <translation>拟合第三个径向畸变项（广角镜头）</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Looking for the board in both recordings...</source>
        <translation>正在两段录像中查找标定板...</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>&lt;b&gt;The search failed.&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;搜索失败。&lt;/b&gt;%1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>(Search stopped: only the frames looked at so far are listed.)</source>
        <translation>（搜索已停止：仅列出目前已查看的帧。）</translation>
    </message>
    <message>
        <location line="+19"/>
        <location line="+1"/>
        <source>found</source>
        <translation>已找到</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+1"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message numerus="yes">
        <location line="+51"/>
        <source>%n frame(s) looked at; the board was found in %1 left and %2 right; in use: %3 with the board in both cameras.</source>
        <translation>
            <numerusform>已查看 %n 帧；左侧 %1 帧、右侧 %2 帧中找到标定板；正在使用 %3 帧（两台相机均找到标定板）。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>At least %1 are needed: check the board size (inner corners) or use more frames.</source>
        <translation>至少需要 %1 个：请检查标定板尺寸（内角点数）或使用更多帧。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Choose the board view</source>
        <translation>请选择标定板视图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a view whose board the left camera saw: its board becomes the world frame.</source>
        <translation>请选择左相机拍到标定板的视图：该标定板将作为世界坐标系。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationWizard</name>
    <message>
        <location filename="../app/calibration_wizard.cc" line="+66"/>
        <source>used</source>
        <translation>已使用</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held out for the check</source>
        <translation>留出用于检验</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>excluded</source>
        <translation>已排除</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>board not found</source>
        <translation>未找到标定板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>left outlier</source>
        <translation>左相机离群</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>right outlier</source>
        <translation>右相机离群</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stereo outlier</source>
        <translation>立体离群</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Finding the board</source>
        <translation>正在查找标定板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrating</source>
        <translation>正在标定</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: %2 of %3</source>
        <translation>%1：%2/%3</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Calibrate Cameras</source>
        <translation>标定相机</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Save Rig</source>
        <translation>保存相机组(&amp;S)</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Could not save the rig</source>
        <translation>无法保存相机组</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The rig could not be written; the calibration is kept, so you can choose another file.

%1</source>
        <translation>无法写入相机组；标定结果已保留，您可以选择其他文件。

%1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Discard the calibration?</source>
        <translation>放弃标定结果？</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The calibration has not been saved. Close the wizard and discard it?</source>
        <translation>标定结果尚未保存。关闭向导并放弃它吗？</translation>
    </message>
</context>
<context>
    <name>swarmtrack::Document</name>
    <message>
        <location filename="../widgets/document/document.cc" line="+85"/>
        <source>The project is read-only: its calibration does not fit its images.

%1

Open a calibration that fits (File &gt; Open Calibration) to edit, import or run.</source>
        <translation>项目为只读：其标定与图像不匹配。

%1

请打开一个匹配的标定（文件 &gt; 打开标定）后再编辑、导入或运行。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::EditActions</name>
    <message>
        <location filename="../app/edit_actions.cc" line="+117"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;已打开&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo History</source>
        <translation>撤销历史</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Undo &amp;History</source>
        <translation>撤销历史(&amp;H)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>T&amp;racks</source>
        <translation>轨迹(&amp;K)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Split at Current Frame</source>
        <translation>在当前帧拆分(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cut the selected track before the current frame into two tracks</source>
        <translation>在当前帧之前将所选轨迹拆分为两条轨迹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Merge...</source>
        <translation>合并(&amp;M)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Join the two selected tracks into one</source>
        <translation>将所选的两条轨迹合并为一条</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S&amp;wap Identities from Current Frame</source>
        <translation>从当前帧起交换身份(&amp;W)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exchange the two selected tracks from the current frame on (fixes an identity switch)</source>
        <translation>从当前帧起交换所选的两条轨迹（修正身份互换）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Relabel...</source>
        <translation>重新标注(&amp;R)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give the selected track a new id or a label</source>
        <translation>为所选轨迹指定新编号或标签</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mark &amp;Verified</source>
        <translation>标记为已核验(&amp;V)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mark the selected tracks as checked by a person (again: unverified); re-runs keep verified tracks</source>
        <translation>将所选轨迹标记为已人工核验（再次执行则取消）；重新运行时保留已核验的轨迹</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Interpolate Gap</source>
        <translation>插值填补间隙(&amp;I)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fill the selected track&apos;s gap around the current frame with the chosen method</source>
        <translation>用所选方法填补所选轨迹在当前帧附近的间隙</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Interpolation Me&amp;thod</source>
        <translation>插值方法(&amp;E)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Linear</source>
        <translation>线性(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Cubic (Catmull-Rom)</source>
        <translation>三次 (Catmull-Rom)(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Natural Cubic Spline</source>
        <translation>自然三次样条(&amp;N)</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+97"/>
        <source>&amp;Delete Track</source>
        <translation>删除轨迹(&amp;D)</translation>
    </message>
    <message>
        <location line="-95"/>
        <source>Delete &amp;Points in Range...</source>
        <translation>删除范围内的点(&amp;P)...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Add Point</source>
        <translation>添加点(&amp;A)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click the object in the left view, then on its epipolar curve in the right view</source>
        <translation>先在左视图中点击目标，再在右视图中点击其极线上的位置</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Ground-Truth Mode</source>
        <translation>真值模式(&amp;G)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click left, then right: the point is added and the frame advances</source>
        <translation>先点左、再点右：添加该点并前进到下一帧</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;New Track</source>
        <translation>新建轨迹(&amp;N)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The next point you add starts a new track</source>
        <translation>下一个添加的点将开始一条新轨迹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Go T&amp;o</source>
        <translation>转到(&amp;O)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Next Frame</source>
        <translation>下一帧</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Previous Frame</source>
        <translation>上一帧</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Next Track</source>
        <translation>下一条轨迹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Previous Track</source>
        <translation>上一条轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start of Selected Track</source>
        <translation>所选轨迹的起点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>End of Selected Track</source>
        <translation>所选轨迹的终点</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message numerus="yes">
        <location line="+42"/>
        <source>&amp;Delete %n Tracks</source>
        <translation>
            <numerusform>删除 %n 条轨迹(&amp;D)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Split needs one selected track that goes on at the current frame.</source>
        <translation>拆分需要选中一条在当前帧仍在继续的轨迹。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge needs two selected tracks.</source>
        <translation>合并需要选中两条轨迹。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Swap needs two selected tracks, one of them still present at the current frame.</source>
        <translation>交换需要选中两条轨迹，其中一条在当前帧仍然存在。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Relabel needs one selected track.</source>
        <translation>重新标记需要选中一条轨迹。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select the tracks to delete first.</source>
        <translation>请先选择要删除的轨迹。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete Points needs one selected track.</source>
        <translation>删除点需要选中一条轨迹。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select the tracks to verify first.</source>
        <translation>请先选择要核验的轨迹。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Interpolate needs one selected track with a gap at the current frame.</source>
        <translation>插值需要选中一条在当前帧有缺口的轨迹。</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Edit refused</source>
        <translation>编辑被拒绝</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Split track %1 at frame %2</source>
        <translation>在第 %2 帧拆分轨迹 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Merge track %1 into track %2</source>
        <translation>将轨迹 %1 合并到轨迹 %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Swap tracks %1 and %2 from frame %3</source>
        <translation>从第 %3 帧起交换轨迹 %1 和 %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Relabel track %1 as %2</source>
        <translation>将轨迹 %1 重新标注为 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Relabel track %1</source>
        <translation>重新标注轨迹 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> &apos;%1&apos;</source>
        <translation> “%1”</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Delete Verified Tracks</source>
        <translation>删除已核验的轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track %1 is verified: a person checked it.</source>
        <translation>轨迹 %1 已核验：有人检查过它。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n of the selected tracks are verified: a person checked them.</source>
        <translation>
            <numerusform>所选轨迹中有 %n 条已核验：有人检查过它们。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Delete anyway? Edit &gt; Undo brings them back.</source>
        <translation>仍要删除吗？编辑 &gt; 撤销可以恢复。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Delete</source>
        <translation>删除(&amp;D)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nothing was deleted.</source>
        <translation>未删除任何内容。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Delete track %1</source>
        <translation>删除轨迹 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Delete %n tracks</source>
        <translation>
            <numerusform>删除 %n 条轨迹</numerusform>
        </translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Delete frames %1-%2 of track %3</source>
        <translation>删除轨迹 %3 的第 %1–%2 帧</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1</source>
        <translation>轨迹 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n tracks</source>
        <translation>
            <numerusform>%n 条轨迹</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Verify %1</source>
        <translation>核验%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unverify %1</source>
        <translation>取消核验%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>linear</source>
        <translation>线性</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>cubic</source>
        <translation>三次</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Interpolate the gap of track %1 at frame %2 (%3)</source>
        <translation>插值填补轨迹 %1 在第 %2 帧的间隙（%3）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Merge Tracks</source>
        <translation>合并轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge track %1 into track %2 (the result keeps id %2).
Where both have a point:</source>
        <translation>将轨迹 %1 合并到轨迹 %2（结果保留编号 %2）。
两条轨迹都有点的帧：</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+1"/>
        <source>Keep track %1&apos;s point</source>
        <translation>保留轨迹 %1 的点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Average the two (3D mean, re-projected)</source>
        <translation>取两者平均（三维均值，重新投影）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Join the gap between them by interpolation</source>
        <translation>通过插值连接两者之间的间隙(&amp;J)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Linear</source>
        <translation>线性</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cubic (Catmull-Rom)</source>
        <translation>三次 (Catmull-Rom)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Natural cubic spline</source>
        <translation>自然三次样条</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Relabel Track %1</source>
        <translation>重新标注轨迹 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Id:</source>
        <translation>编号(&amp;I)：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>free text, e.g. a category</source>
        <translation>自由文本，例如类别</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Label:</source>
        <translation>标签(&amp;L)：</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Track %1 already exists: choose a free id (next free: %2).</source>
        <translation>轨迹 %1 已存在：请选择未使用的编号（下一个可用：%2）。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Delete Points of Track %1</source>
        <translation>删除轨迹 %1 的点</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;From frame:</source>
        <translation>起始帧(&amp;F)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;To frame:</source>
        <translation>结束帧(&amp;T)：</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Track %1 (frames %2-%3)</source>
        <translation>轨迹 %1（第 %2–%3 帧）</translation>
    </message>
    <message>
        <location line="+26"/>
        <source> or </source>
        <translation> 或 </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Keyboard Shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Filter</source>
        <translation>筛选</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Drag a track&apos;s marker: correct the point (re-triangulated, snaps to a detection)</source>
        <translation>拖动轨迹标记：修正该点（重新三角化，吸附到检测结果）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left drag</source>
        <translation>左键拖动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a marker without snapping</source>
        <translation>拖动标记但不吸附</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shift+Left drag</source>
        <translation>Shift+左键拖动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a track / add it to the selection</source>
        <translation>选择轨迹 / 添加到选择</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Click / Ctrl+Click</source>
        <translation>单击 / Ctrl+单击</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pan / zoom the image</source>
        <translation>平移 / 缩放图像</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Drag off the markers / Wheel</source>
        <translation>在标记外拖动 / 滚轮</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adding a point: take back the left click</source>
        <translation>添加点时：撤回左视图中的点击</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right click</source>
        <translation>右键单击</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Menu</source>
        <translation>菜单</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Command</source>
        <translation>命令</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shortcut</source>
        <translation>快捷键</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Image views</source>
        <translation>图像视图</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ErrorText</name>
    <message>
        <location filename="../widgets/document/error_text.cc" line="+11"/>
        <source>A value or an option is not valid.</source>
        <translation>某个数值或选项无效。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file does not exist or cannot be opened.</source>
        <translation>文件不存在或无法打开。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file is not in the expected format.</source>
        <translation>文件格式不符合要求。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file is readable, but its content is not valid.</source>
        <translation>文件可以读取，但内容无效。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file was written by a newer version of SwarmTrack.</source>
        <translation>该文件由更新版本的 SwarmTrack 写入。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reading or writing the file failed.</source>
        <translation>读取或写入文件失败。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The operation was cancelled.</source>
        <translation>操作已取消。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SwarmTrack hit an internal error. Please report it.</source>
        <translation>SwarmTrack 发生内部错误，请报告此问题。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>An unknown error occurred.</source>
        <translation>发生未知错误。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>line %1</source>
        <translation>第 %1 行</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>field “%1”</source>
        <comment>a key of a YAML/JSON file or a CSV column</comment>
        <translation>字段“%1”</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, </source>
        <comment>between parts of a location</comment>
        <translation>，</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Location: %1</source>
        <translation>位置：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Details: %1</source>
        <translation>详细信息：%1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::EvaluationPanel</name>
    <message>
        <location filename="../widgets/panels/evaluation_panel.cc" line="+349"/>
        <source>Load Ground Truth...</source>
        <translation>加载真值...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World (3D)</source>
        <translation>世界坐标（三维）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Images (2D)</source>
        <translation>图像（二维）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where distances are measured; automatic uses 3D when every point has a position</source>
        <translation>在何处度量距离；自动模式在每个点都有三维位置时使用三维</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>A track point within this 3D distance of a truth point matches it</source>
        <translation>与真值点的三维距离在此范围内的轨迹点视为匹配</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The match threshold in both images, for image space</source>
        <translation>图像空间中两幅图像的匹配阈值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Space:</source>
        <translation>空间：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>kappa:</source>
        <translation>kappa：</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Only tracks with errors</source>
        <translation>仅显示有误的轨迹</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>No ground truth: load one to evaluate the tracks.</source>
        <translation>没有真值：请加载真值以评估轨迹。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No tracks to evaluate.</source>
        <translation>没有可评估的轨迹。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Evaluating...</source>
        <translation>正在评估...</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Could not evaluate: %1</source>
        <translation>无法评估：%1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>CT</source>
        <translation>CT</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correctness (CT): the share of the ground truth&apos;s frames that correct tracks hold (L_c / L_g). A track is correct when it stays within kappa of one object on every frame.</source>
        <translation>正确率 (CT)：真值各帧中由正确轨迹覆盖的比例 (L_c / L_g)。轨迹在每一帧都处于同一目标的 kappa 范围内即为正确。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Completeness (CP): the share of objects followed by one complete track, that is a correct track on exactly the object&apos;s frames (n_c / n_g).</source>
        <translation>完整率 (CP)：由一条完整轨迹跟随的目标所占比例；完整轨迹即恰好覆盖该目标所有帧的正确轨迹 (n_c / n_g)。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Precision (PR): the share of all track frames that belong to correct tracks (L_c / L_r). Switches, stray points, duplicates and ghosts lower it.</source>
        <translation>精确率 (PR)：所有轨迹帧中属于正确轨迹的比例 (L_c / L_r)。切换、偏离点、重复和幽灵轨迹都会降低它。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Multiple-object tracking accuracy (CLEAR-MOT): 1 - (missed object points + track points on no object + identity switches) / object points. 100 % is perfect; it can drop below 0.</source>
        <translation>多目标跟踪准确度 (CLEAR-MOT)：1 -（漏检的目标点 + 不在任何目标上的轨迹点 + 身份切换）/ 目标点数。100 % 为完美，可能低于 0。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Identity F1: how much of the time each object keeps one track, after the best one-to-one pairing of tracks and objects (2 IDTP / (L_g + L_r)).</source>
        <translation>身份 F1：在轨迹与目标的最佳一一配对下，每个目标保持同一轨迹的时间比例 (2 IDTP / (L_g + L_r))。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Identity switches: an object followed by another track than at its last match</source>
        <translation>身份切换：跟随某目标的轨迹与其上次匹配时不同</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fragmentations: an object that was followed, lost, then followed again</source>
        <translation>碎片化：目标被跟随、丢失后又被重新跟随</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>False positives: track points near no object</source>
        <translation>误检：不靠近任何目标的轨迹点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misses (false negatives): object points near no track</source>
        <translation>漏检：不靠近任何轨迹的目标点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multiple-object tracking precision (CLEAR-MOT): the mean distance between the matched track points and their objects; lower is better, at most kappa.</source>
        <translation>多目标跟踪精度 (CLEAR-MOT)：匹配的轨迹点与其目标之间的平均距离；越小越好，最大为 kappa。</translation>
    </message>
    <message numerus="yes">
        <location line="+163"/>
        <source>%n track(s). On one object throughout: %1 · on part of one: %2 · duplicates: %3 · switches or stray points: %4 · ghosts: %5. Objects in the ground truth: %6.</source>
        <translation>
            <numerusform>%n 条轨迹。全程跟随同一目标：%1 · 跟随目标的一部分：%2 · 重复：%3 · 切换或偏离点：%4 · 幽灵轨迹：%5。真值中的目标：%6。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>In the paper&apos;s terms: %1 complete, %2 correct but not complete, %3 duplicate and %4 false tracks.</source>
        <translation>按论文的术语：%1 条完整、%2 条正确但不完整、%3 条重复、%4 条错误轨迹。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Evaluated in %1 s, kappa %2 (%3). Click a track to see where it goes wrong.</source>
        <translation>评估用时 %1 秒，kappa %2（%3）。点击轨迹查看其出错位置。</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>CP</source>
        <translation>CP</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PR</source>
        <translation>PR</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MOTA</source>
        <translation>MOTA</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>IDF1</source>
        <translation>IDF1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ID switches</source>
        <translation>身份切换</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fragments</source>
        <translation>碎片</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>False pos.</source>
        <translation>误检</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misses</source>
        <translation>漏检</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MOTP</source>
        <translation>MOTP</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>The figures keep the last valid options: %1</source>
        <translation>数值沿用上次有效的选项：%1</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Could not load the ground truth: %1</source>
        <translation>无法加载真值：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Could not load the ground truth</source>
        <translation>无法加载真值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not load the ground truth from
%1

%2

Nothing was changed.</source>
        <translation>无法从以下文件加载真值：
%1

%2

未做任何更改。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Load Ground Truth</source>
        <translation>加载真值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tracks CSV (*.csv);;All (*)</source>
        <translation>轨迹 CSV (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Ground truth: none</source>
        <translation>真值：无</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Ground truth: %n track(s)</source>
        <translation>
            <numerusform>真值：%n 条轨迹</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>Ground truth: %n track(s) from %1</source>
        <translation>
            <numerusform>真值：%n 条轨迹，来自 %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+31"/>
        <source>px</source>
        <translation>像素</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>3D</source>
        <translation>三维</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>images</source>
        <translation>图像</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ExportDialog</name>
    <message>
        <location filename="../app/export_dialog.cc" line="+43"/>
        <location line="+81"/>
        <source>Export Tracks</source>
        <translation>导出轨迹</translation>
    </message>
    <message>
        <location line="-76"/>
        <source>Tracks CSV</source>
        <translation>轨迹 CSV</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>DLTdv8 xyzpts CSV (3D points)</source>
        <translation>DLTdv8 xyzpts CSV（三维点）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>DLTdv8 xypts CSV (image points)</source>
        <translation>DLTdv8 xypts CSV（图像点）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JSON with metadata (rig, units, parameters, version)</source>
        <translation>带元数据的 JSON（相机组、单位、参数、版本）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Needs a calibration (the image heights)</source>
        <translation>需要标定（图像高度）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Format:</source>
        <translation>格式(&amp;F)：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;All tracks</source>
        <translation>全部轨迹(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Selected tracks</source>
        <translation>所选轨迹(&amp;S)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Verified points only</source>
        <translation>仅已核验的点(&amp;V)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Tracks:</source>
        <translation>轨迹：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>F&amp;ile:</source>
        <translation>文件(&amp;I)：</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Export (*%1)</source>
        <translation>导出 (*%1)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Writes %1</source>
        <translation>写入 %1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::FileReadTask</name>
    <message>
        <location filename="../widgets/tasks/file_read_task.cc" line="+44"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop waiting for this file; the open project stays as it is</source>
        <translation>不再等待此文件；已打开的项目保持不变</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Reading %1...</source>
        <translation>正在读取 %1…</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ImageView</name>
    <message>
        <location filename="../widgets/image_views/image_view.cc" line="+44"/>
        <location line="+81"/>
        <source>No images</source>
        <translation>无图像</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Frame %1 cannot be read</source>
        <translation>无法读取第 %1 帧</translation>
    </message>
</context>
<context>
    <name>swarmtrack::MainToolBar</name>
    <message>
        <location filename="../app/main_toolbar.cc" line="+36"/>
        <source>Main Toolbar</source>
        <translation>主工具栏</translation>
    </message>
</context>
<context>
    <name>swarmtrack::MainWindow</name>
    <message>
        <location filename="../app/main_window.cc" line="+193"/>
        <source>Read-only, because the calibration does not fit the images (%1). Open a calibration that fits (File &gt; Open Calibration) to edit, import or run.</source>
        <translation>只读：标定与图像不匹配（%1）。请打开一个匹配的标定（文件 &gt; 打开标定）后再编辑、导入或运行。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Timeline</source>
        <translation>时间轴</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tracks</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Statistics</source>
        <translation>统计</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;New Project...</source>
        <translation>新建项目(&amp;N)...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open &amp;Calibration...</source>
        <translation>打开标定(&amp;C)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Calibration</source>
        <translation>打开标定</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+538"/>
        <source>Calibration (*.yml *.yaml *.xml *.json);;All (*)</source>
        <translation>标定文件 (*.yml *.yaml *.xml *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="-535"/>
        <source>Open &amp;Tracks...</source>
        <translation>打开轨迹(&amp;T)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Tracks</source>
        <translation>打开轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+5"/>
        <source>Tracks CSV (*.csv);;All (*)</source>
        <translation>轨迹 CSV (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Open &amp;Ground Truth...</source>
        <translation>打开真值(&amp;G)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Ground Truth</source>
        <translation>打开真值</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open &amp;Left Detections...</source>
        <translation>打开左视图检测结果(&amp;L)...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open &amp;Right Detections...</source>
        <translation>打开右视图检测结果(&amp;R)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Left Detections</source>
        <translation>打开左视图检测结果</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open Right Detections</source>
        <translation>打开右视图检测结果</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Detections CSV (*.csv);;All (*)</source>
        <translation>检测结果 CSV (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open &amp;Demo</source>
        <translation>打开演示(&amp;D)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A simulated swarm of 150 objects over 200 frames, with its calibration and ground truth; generated on first use</source>
        <translation>一个包含 150 个目标、共 200 帧的模拟群体，附带标定和真值；首次使用时生成</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Si&amp;mulation Folder...</source>
        <translation>打开模拟文件夹(&amp;M)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Simulation Folder</source>
        <translation>打开模拟文件夹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>O&amp;pen Recent</source>
        <translation>最近打开(&amp;J)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Trac&amp;ks As...</source>
        <translation>轨迹另存为(&amp;V)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save Tracks</source>
        <translation>保存轨迹</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tracks CSV (*.csv)</source>
        <translation>轨迹 CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>save the tracks</source>
        <translation>保存轨迹</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Select &amp;None</source>
        <translation>取消选择(&amp;N)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Calibrate Cameras...</source>
        <translation>标定相机(&amp;C)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Make a rig file from recordings of a chessboard or circle grid</source>
        <translation>根据棋盘格或圆点阵列标定板的录像生成相机组文件</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;About SwarmTrack</source>
        <translation>关于 SwarmTrack(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Images</source>
        <translation>图像(&amp;I)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit to Window</source>
        <translation>适应窗口(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Actual Size (1:1)</source>
        <translation>实际大小 (1:1)(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Synced Zoom</source>
        <translation>同步缩放(&amp;S)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Detections</source>
        <translation>检测结果(&amp;D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Track &amp;Markers</source>
        <translation>轨迹标记(&amp;M)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Trails</source>
        <translation>尾迹(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Epipolar Curve on Hover</source>
        <translation>悬停时显示极线(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track &amp;Ids</source>
        <translation>轨迹编号(&amp;I)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Trail &amp;Length</source>
        <translation>尾迹长度(&amp;L)</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n 帧</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;3D View</source>
        <translation>三维视图(&amp;3)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Reset Camera</source>
        <translation>重置相机(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Front</source>
        <translation>前视图(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Top</source>
        <translation>顶视图(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From &amp;Left Camera</source>
        <translation>从左相机看(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From R&amp;ight Camera</source>
        <translation>从右相机看(&amp;I)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Colour by &amp;Speed</source>
        <translation>按速度着色(&amp;S)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Dim Unselected Tracks</source>
        <translation>淡化未选中的轨迹(&amp;D)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>While tracks are selected, draw the other tracks faint, so the selection stands out</source>
        <translation>选中轨迹时，将其他轨迹绘制为淡色，使选中的轨迹更突出</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Time &amp;Window</source>
        <translation>时间窗口(&amp;W)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Whole Tracks</source>
        <translation>完整轨迹</translation>
    </message>
    <message numerus="yes">
        <location line="+0"/>
        <source>±%n Frames</source>
        <translation>
            <numerusform>±%n 帧</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>F&amp;rame</source>
        <translation>帧(&amp;R)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Full Screen</source>
        <translation>全屏(&amp;F)</translation>
    </message>
    <message numerus="yes">
        <location line="+26"/>
        <source>Frame %1 of %2  |  %n track(s)</source>
        <translation>
            <numerusform>第 %1 帧，共 %2 帧  |  %n 条轨迹</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>  |  %n selected</source>
        <translation>
            <numerusform>  |  已选 %n 条</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1[*] - SwarmTrack</source>
        <translation>%1[*] - SwarmTrack</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not %1.</source>
        <translation>无法%1。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not %1</source>
        <translation>无法%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not %1 from
%2

%3

Nothing was changed.</source>
        <translation>无法从以下文件%1：
%2

%3

未做任何更改。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Saved the rig to %1.</source>
        <translation>已将相机组保存到 %1。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>open the calibration</source>
        <translation>打开标定</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The calibration does not fit the images; nothing was changed.</source>
        <translation>标定与图像不匹配；未做任何更改。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The calibration does not fit the images</source>
        <translation>标定与图像不匹配</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 does not fit the images of the project:

%2

Nothing was changed.</source>
        <translation>%1 与项目的图像不匹配：

%2

未做任何更改。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A run is going</source>
        <translation>有任务正在运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The calibration cannot change while a run goes. Cancel it first.</source>
        <translation>运行期间不能更改标定。请先取消运行。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tracks of the Previous Calibration</source>
        <translation>之前标定的轨迹</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>The project has %n track(s), made with the previous calibration.</source>
        <translation>
            <numerusform>项目有 %n 条用之前的标定得到的轨迹。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Keep them and re-triangulate their 3D positions from their image positions with the new calibration, or clear them? Either way, Undo brings back the previous calibration and tracks.</source>
        <translation>保留这些轨迹并用新的标定根据其图像位置重新三角化三维位置，还是清除它们？无论哪种方式，撤销都会恢复之前的标定和轨迹。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Keep and Re-triangulate</source>
        <translation>保留并重新三角化(&amp;K)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;lear the Tracks</source>
        <translation>清除轨迹(&amp;L)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The calibration was not changed.</source>
        <translation>标定未更改。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibration %1 in use.</source>
        <translation>正在使用标定 %1。</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n point(s) re-triangulated</source>
        <translation>
            <numerusform>重新三角化了 %n 个点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>, %n without a 3D position now</source>
        <translation>
            <numerusform>，%n 个现在没有三维位置</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>, %n without image positions kept as they were</source>
        <translation>
            <numerusform>，%n 个没有图像位置的点保持不变</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%n track(s) cleared.</source>
        <translation>
            <numerusform>已清除 %n 条轨迹。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Use Calibration %1</source>
        <translation>使用标定 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not open the tracks</source>
        <translation>无法打开轨迹</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+1"/>
        <source>open the tracks</source>
        <translation>打开轨迹</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+1"/>
        <source>open the ground truth</source>
        <translation>打开真值</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Could not open the detections</source>
        <translation>无法打开检测结果</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+2"/>
        <source>open the detections</source>
        <translation>打开检测结果</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1 (ground truth shown as tracks)</source>
        <translation>%1（真值显示为轨迹）</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Preparing the demo...</source>
        <translation>正在准备演示...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Demo</source>
        <translation>打开演示</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Generating the demo: %1 %2 of %3</source>
        <translation>正在生成演示：%1 %2/%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (%1 s left)</source>
        <translation>（剩余 %1 秒）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Preparing the demo in %1...</source>
        <translation>正在 %1 中准备演示...</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Could not generate the demo</source>
        <translation>无法生成演示</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not generate the demo in
%1

%2</source>
        <translation>无法在以下位置生成演示：
%1

%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Demo generation cancelled.</source>
        <translation>已取消生成演示。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>New Project</source>
        <translation>新建项目</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Video</source>
        <translation>视频</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image Sequence Folder</source>
        <translation>图像序列文件夹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Videos (*.avi *.mp4 *.mkv *.mov)</source>
        <translation>视频 (*.avi *.mp4 *.mkv *.mov)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left video or image folder:</source>
        <translation>左视频或图像文件夹：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right video or image folder:</source>
        <translation>右视频或图像文件夹：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration:</source>
        <translation>标定：</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulation</source>
        <translation>模拟</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>project</source>
        <translation>项目</translation>
    </message>
    <message>
        <location line="-147"/>
        <source>the left video or image folder</source>
        <translation>左侧视频或图像文件夹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the right video or image folder</source>
        <translation>右侧视频或图像文件夹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the calibration</source>
        <translation>标定文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Could not create the project</source>
        <translation>无法创建项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new project needs %1.

Nothing was changed.</source>
        <translation>新项目需要%1。

未做任何更改。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message>
        <location line="+145"/>
        <source>tracks</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ground truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left detections</source>
        <translation>左视图检测结果</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right detections</source>
        <translation>右视图检测结果</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>SwarmTrack %1
Qt %2 (built with %3)
VTK %4
OpenCV %5</source>
        <translation>SwarmTrack %1
Qt %2（编译时版本 %3）
VTK %4
OpenCV %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>About SwarmTrack</source>
        <translation>关于 SwarmTrack</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;h3&gt;SwarmTrack&lt;/h3&gt;&lt;p&gt;3D trajectories of swarms from two synchronized, calibrated cameras, by joint stereo matching and tracking.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;SwarmTrack&lt;/h3&gt;&lt;p&gt;通过联合立体匹配与跟踪，从两台同步且已标定的相机重建群体的三维轨迹。&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/main_window.h" line="+206"/>
        <source>Stopped reading %1; nothing was changed.</source>
        <translation>已停止读取 %1；未做任何更改。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::OptionsForm</name>
    <message>
        <location filename="../widgets/panels/options_form.cc" line="+121"/>
        <source>&apos;%1&apos; is not a number</source>
        <translation>“%1”不是数字</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>&apos;%1&apos; is not a whole number</source>
        <translation>“%1”不是整数</translation>
    </message>
</context>
<context>
    <name>swarmtrack::OptionsPanel</name>
    <message>
        <location line="+190"/>
        <source>&amp;Defaults</source>
        <translation>默认值(&amp;D)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Put every option back to its default value</source>
        <translation>将所有选项恢复为默认值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Start the run in the background</source>
        <translation>在后台开始运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the marked options first:
%1</source>
        <translation>请先修正标记的选项：
%1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::PointEditTool</name>
    <message>
        <location filename="../widgets/image_views/point_edit_tool.cc" line="+30"/>
        <source>no 3D</source>
        <translation>无三维点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 / %2 px</source>
        <translation>%1 / %2 像素</translation>
    </message>
    <message>
        <location line="+186"/>
        <source>Open a calibration first: points are moved in both views.</source>
        <translation>请先打开标定：点会在两个视图中同时移动。</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>cannot triangulate</source>
        <translation>无法三角化</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Move the %1 point of track %2 at frame %3</source>
        <translation>移动轨迹 %2 在第 %3 帧的%1点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left</source>
        <translation>左视图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>右视图</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>  (snapped)</source>
        <translation>  （已吸附）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Track %1, frame %2: reprojection error %3 (Shift: no snapping)</source>
        <translation>轨迹 %1，第 %2 帧：重投影误差 %3（Shift：不吸附）</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>a new track</source>
        <translation>新轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>track %1</source>
        <translation>轨迹 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Add to %1: click the object in the left view (Shift: no snapping)</source>
        <translation>添加到%1：在左视图中点击目标（Shift：不吸附）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add to %1: click it in the right view, on the epipolar curve (right click: redo the left click)</source>
        <translation>添加到%1：在右视图的极线上点击该目标（右键：重新在左视图点击）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Adding points needs a metric calibration.</source>
        <translation>添加点需要度量标定。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Click the object in the left view first.</source>
        <translation>请先在左视图中点击目标。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Add a point to track %1 at frame %2</source>
        <translation>在第 %2 帧为轨迹 %1 添加点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create track %1 at frame %2</source>
        <translation>在第 %2 帧创建轨迹 %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Added a point to track %1 at frame %2: reprojection error %3</source>
        <translation>已在第 %2 帧向轨迹 %1 添加一个点：重投影误差 %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Created track %1 at frame %2: reprojection error %3</source>
        <translation>已在第 %2 帧创建轨迹 %1：重投影误差 %3</translation>
    </message>
</context>
<context>
    <name>swarmtrack::PreferencesDialog</name>
    <message>
        <location filename="../app/preferences_dialog.cc" line="+19"/>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>System Default (%1)</source>
        <translation>系统默认（%1）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The new language is used when SwarmTrack is started next time.</source>
        <translation>新语言将在下次启动 SwarmTrack 时生效。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;Preferences...</source>
        <translation>首选项(&amp;P)...</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ProjectActions</name>
    <message>
        <location filename="../app/project_actions.cc" line="+76"/>
        <source>&amp;Open Project...</source>
        <translation>打开项目(&amp;O)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open a SwarmTrack project (.swarmproj)</source>
        <translation>打开 SwarmTrack 项目 (.swarmproj)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Close Pro&amp;ject</source>
        <translation>关闭项目(&amp;W)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Close the project and start from an empty one</source>
        <translation>关闭项目并从空项目开始</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Save Project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save the project and its tracks</source>
        <translation>保存项目及其轨迹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Project &amp;As...</source>
        <translation>项目另存为(&amp;A)...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Project As</source>
        <translation>项目另存为</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+165"/>
        <source>SwarmTrack projects (*.swarmproj)</source>
        <translation>SwarmTrack 项目 (*.swarmproj)</translation>
    </message>
    <message>
        <location line="-159"/>
        <source>&amp;Export...</source>
        <translation>导出(&amp;E)...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export tracks as tracks CSV, DLTdv8 xypts/xyzpts CSV or JSON with metadata</source>
        <translation>将轨迹导出为轨迹 CSV、DLTdv8 xypts/xyzpts CSV 或带元数据的 JSON</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Import Tracks...</source>
        <translation>导入轨迹(&amp;I)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Replace the tracks with a tracks CSV or DLTdv8 xyzpts/xypts file (undoable)</source>
        <translation>用轨迹 CSV 或 DLTdv8 xyzpts/xypts 文件替换当前轨迹（可撤销）</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Open Project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SwarmTrack projects (*.swarmproj);;All files (*)</source>
        <translation>SwarmTrack 项目 (*.swarmproj);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Stopped opening %1; nothing was changed.</source>
        <translation>已停止打开 %1；未做任何更改。</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+21"/>
        <source>Could not open the project</source>
        <translation>无法打开项目</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Could not open the project %1:

%2

Nothing was changed.</source>
        <translation>无法打开项目 %1：

%2

未做任何更改。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Opened %1.</source>
        <translation>已打开 %1。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Could not open the project %1: a file it refers to is not usable.

%2

Nothing was changed.</source>
        <translation>无法打开项目 %1：其引用的某个文件不可用。

%2

未做任何更改。</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>The rig does not fit the images</source>
        <translation>相机组与图像不匹配</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 opens read-only: its calibration does not fit its images.

%2

Edits, imports and runs are refused until a calibration that fits replaces it (File &gt; Open Calibration).</source>
        <translation>%1 以只读方式打开：其标定与图像不匹配。

%2

在用匹配的标定替换它之前（文件 &gt; 打开标定），编辑、导入和运行均被拒绝。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project</source>
        <translation>该项目</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Closed the project.</source>
        <translation>已关闭项目。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save Project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Could not save the project</source>
        <translation>无法保存项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not save the project %1:

%2

The files on disk were not replaced.</source>
        <translation>无法保存项目 %1：

%2

磁盘上的文件未被替换。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Saved %1.</source>
        <translation>已保存 %1。</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>The untitled project</source>
        <translation>未命名项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unsaved Changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes.</source>
        <translation>%1 有未保存的更改。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save them before going on?</source>
        <translation>继续之前是否保存？</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Could not export the tracks</source>
        <translation>无法导出轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not export the tracks to %1:

%2</source>
        <translation>无法将轨迹导出到 %1：

%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported to %1 (%2).</source>
        <translation>已导出到 %1（%2）。</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+36"/>
        <source>Import Tracks</source>
        <translation>导入轨迹</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>Tracks CSV or DLTdv8 xyzpts/xypts (*.csv);;JSON tracks (*.json);;All files (*)</source>
        <translation>轨迹 CSV 或 DLTdv8 xyzpts/xypts (*.csv);;JSON 轨迹 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+11"/>
        <location line="+14"/>
        <source>Could not import the tracks</source>
        <translation>无法导入轨迹</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>%1 is neither a tracks CSV (header track_id,frame,...) nor a DLTdv8 file (pt1_X,... or pt1_cam1_X,...).

Nothing was changed.</source>
        <translation>%1 既不是轨迹 CSV（表头 track_id,frame,...），也不是 DLTdv8 文件（pt1_X,... 或 pt1_cam1_X,...）。

未做任何更改。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Could not import the tracks from %1:

%2

Nothing was changed.</source>
        <translation>无法从 %1 导入轨迹：

%2

未做任何更改。</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>Imported %n track(s) from %1.</source>
        <translation>
            <numerusform>已从 %1 导入 %n 条轨迹。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Autosave failed: cannot create %1</source>
        <translation>自动保存失败：无法创建 %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Could not restore the unsaved work</source>
        <translation>无法恢复未保存的工作</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The recovery file %1 cannot be read:

%2</source>
        <translation>无法读取恢复文件 %1：

%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Restore Unsaved Work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SwarmTrack did not close properly. Restore the unsaved changes of %1 from %2?</source>
        <translation>SwarmTrack 上次未正常关闭。是否从 %2 恢复 %1 的未保存更改？</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>an untitled project</source>
        <translation>未命名项目</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Restore</source>
        <translation>恢复(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Discard</source>
        <translation>丢弃(&amp;D)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Restored the unsaved work from %1.</source>
        <translation>已从 %1 恢复未保存的工作。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ProofreadingStage</name>
    <message>
        <location filename="../tools/docshots/proofreading_stage.cc" line="+100"/>
        <source>Identity switch of tracks %1 and %2 at frame %3 (staged)</source>
        <translation>轨迹 %1 与 %2 在第 %3 帧的身份互换（暂存）</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Delete frame %1 of track %2 (staged)</source>
        <translation>删除轨迹 %2 的第 %1 帧（暂存）</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Verify tracks %1 (staged)</source>
        <translation>核验轨迹 %1（暂存）</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Verify track %1 up to frame %2 (staged)</source>
        <translation>核验轨迹 %1 至第 %2 帧（暂存）</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReconstructionOptionsPanel</name>
    <message>
        <location filename="../widgets/panels/reconstruction_options_panel.cc" line="+15"/>
        <source>Frames</source>
        <translation>帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run on</source>
        <translation>运行范围</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All frames, or a range: then only the tracks&apos; points inside the range are replaced. Verified tracks are never changed, and the blobs they use are left out of the run.</source>
        <translation>全部帧或某个范围：选择范围时只替换范围内的轨迹点。已核验的轨迹不会被修改，其使用的斑点也不参与运行。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>all frames</source>
        <translation>全部帧</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a frame range</source>
        <translation>帧范围</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>First frame of the range, counted from 0.</source>
        <translation>范围的起始帧，从 0 开始计数。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>First frame</source>
        <translation>起始帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last frame</source>
        <translation>结束帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last frame of the range, included; -1 = the end of the recording.</source>
        <translation>范围的最后一帧（含）；-1 = 录像末尾。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detect blobs first</source>
        <translation>先检测斑点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detect the blobs in the images again (with the options of Tools &gt; Detect) before reconstructing; the new detections replace the loaded ones.</source>
        <translation>重建前重新检测图像中的斑点（使用“工具 &gt; 检测”中的选项）；新的检测结果将替换已加载的结果。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewActions</name>
    <message>
        <location filename="../widgets/panels/review_actions.cc" line="+45"/>
        <source>Review</source>
        <translation>审查</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Evaluation</source>
        <translation>评估</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Re&amp;view Queue</source>
        <translation>审查队列(&amp;Q)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the ranked queue of suspicious places</source>
        <translation>显示按优先级排序的可疑位置队列</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Next Suspicious</source>
        <translation>下一个可疑位置(&amp;N)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Go to the next suspicious place that is not yet reviewed, select its tracks and frame them (N)</source>
        <translation>转到下一个尚未审查的可疑位置，选中并框显其轨迹（N）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Previous Suspicious</source>
        <translation>上一个可疑位置(&amp;P)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Go to the previous suspicious place (Shift+N)</source>
        <translation>转到上一个可疑位置（Shift+N）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Evaluate...</source>
        <translation>评估(&amp;E)...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Score the tracks against a ground truth: CT, CP, PR, MOTA, IDF1 and each track&apos;s first error</source>
        <translation>对照真值为轨迹评分：CT、CP、PR、MOTA、IDF1 以及每条轨迹的首个错误</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewQueueModel</name>
    <message>
        <location filename="../widgets/panels/review_queue_model.cc" line="+21"/>
        <source>Start</source>
        <translation>起点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>End</source>
        <translation>终点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jump</source>
        <translation>跳变</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reprojection</source>
        <translation>重投影</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Close approach</source>
        <translation>近距离</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Short track</source>
        <translation>短轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Broken track</source>
        <translation>断开的轨迹</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>track %1 starts at frame %2, %3 from the image border, with no track ending just before</source>
        <translation>轨迹 %1 在第 %2 帧开始，距图像边缘 %3，之前不久没有轨迹结束</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 starts at frame %2, %3 inside the volume, with no track ending just before</source>
        <translation>轨迹 %1 在第 %2 帧开始，位于体积内 %3 处，之前不久没有轨迹结束</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>track %1 ends at frame %2, %3 from the image border, with no track starting just after</source>
        <translation>轨迹 %1 在第 %2 帧结束，距图像边缘 %3，之后不久没有轨迹开始</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 ends at frame %2, %3 inside the volume, with no track starting just after</source>
        <translation>轨迹 %1 在第 %2 帧结束，位于体积内 %3 处，之后不久没有轨迹开始</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>track %1 jumps %2 at frame %3 (%4 times the jump limit)</source>
        <translation>轨迹 %1 在第 %3 帧跳跃 %2（跳跃上限的 %4 倍）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 reprojects %2 from its image positions at frame %3</source>
        <translation>轨迹 %1 在第 %3 帧的重投影与其图像位置相差 %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>tracks %1 and %2 come within %3 at frame %4</source>
        <translation>轨迹 %1 与 %2 在第 %4 帧相距 %3 以内</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>track %1 has only %n point(s)</source>
        <translation>
            <numerusform>轨迹 %1 只有 %n 个点</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 ends at frame %2</source>
        <translation>轨迹 %1 在第 %2 帧结束</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>track %1 starts in the same frame %2 away</source>
        <translation>轨迹 %1 在同一帧开始，相距 %2</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>track %1 starts %n frame(s) later %2 away</source>
        <translation>
            <numerusform>轨迹 %1 在 %n 帧后开始，相距 %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>track %1 starts %n frame(s) earlier %2 away</source>
        <translation>
            <numerusform>轨迹 %1 提前 %n 帧开始，相距 %2</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1; %2</source>
        <translation>%1；%2</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>✓ %1</source>
        <translation>✓ %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1
Reviewed: every track involved is verified.</source>
        <translation>%1
已审查：涉及的所有轨迹均已核验。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tracks</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Score</source>
        <translation>分数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reason</source>
        <translation>原因</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The estimated chance that this place holds a tracking error: the share of such places that were errors on simulated recordings with a known truth. The queue&apos;s rank.</source>
        <translation>此处存在跟踪错误的估计概率：在已知真值的模拟录像中，此类位置为错误的比例。队列按此排序。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewQueuePanel</name>
    <message>
        <location filename="../widgets/panels/review_queue_panel.cc" line="+65"/>
        <source>▲ Previous</source>
        <translation>▲ 上一个</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous suspicious place (Shift+N)</source>
        <translation>上一个可疑位置（Shift+N）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>▼ Next</source>
        <translation>▼ 下一个</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next suspicious place that is not yet reviewed (N)</source>
        <translation>下一个尚未审查的可疑位置（N）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Thresholds</source>
        <translation>阈值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>What counts as suspicious</source>
        <translation>判定为可疑的条件</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>No tracks to review.</source>
        <translation>没有需要审查的轨迹。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Updating the queue...</source>
        <translation>正在更新队列...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Could not build the queue: %1</source>
        <translation>无法构建队列：%1</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Smooth motion</source>
        <translation>平滑运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Nearest neighbour</source>
        <translation>最近邻</translation>
    </message>
    <message>
        <location line="+19"/>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jump model:</source>
        <translation>跳变模型：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jump beyond (eps_k):</source>
        <translation>跳变阈值 (eps_k)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jump in images:</source>
        <translation>图像中的跳变：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close approach within:</source>
        <translation>近距离接近阈值：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close in images:</source>
        <translation>图像中的接近：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Broken track within:</source>
        <translation>断开轨迹的范围：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reprojection error over:</source>
        <translation>重投影误差超过：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expected near image border:</source>
        <translation>靠近图像边缘时视为正常：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expected near volume face:</source>
        <translation>靠近体积边界时视为正常：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Short track below (points):</source>
        <translation>短轨迹阈值（点数）：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A 3D deviation from the motion model larger than this is a jump</source>
        <translation>与运动模型的三维偏差大于此值即视为跳变</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Two tracks closer than this in 3D at the same frame may have swapped</source>
        <translation>同一帧中三维距离小于此值的两条轨迹可能发生了互换</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A track that starts soon after another ended, this close to where the ended one would be, continues it: one place for both</source>
        <translation>若一条轨迹在另一条结束后不久、在其应在位置的这一距离内开始，则视为其延续：两者合为一处</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tracks that start or end this close to an image border are expected</source>
        <translation>在距图像边缘此距离内开始或结束的轨迹视为正常</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tracks that start or end this close to a face of the tracks&apos; volume are expected</source>
        <translation>在距轨迹体积边界此距离内开始或结束的轨迹视为正常</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>The queue keeps its last thresholds: %1</source>
        <translation>队列沿用上次的阈值：%1</translation>
    </message>
    <message numerus="yes">
        <location line="+45"/>
        <source>Verified %1 of %n track(s)  ·  %2 of %3 place(s) left</source>
        <translation>
            <numerusform>已核验 %1/%n 条轨迹  ·  剩余 %2/%3 个位置</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No places to review</source>
        <translation>没有需要审查的位置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 of %2 places reviewed</source>
        <translation>已审查 %1/%2 个位置</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%n suspicious place(s), found in %1 s</source>
        <translation>
            <numerusform>%n 个可疑位置，用时 %1 秒</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The queue is being built...</source>
        <translation>正在构建队列...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The queue is empty.</source>
        <translation>队列为空。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Every place in the queue is reviewed.</source>
        <translation>队列中的所有位置均已审查。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Place %1 of %2: %3</source>
        <translation>位置 %1/%2：%3</translation>
    </message>
</context>
<context>
    <name>swarmtrack::RunActions</name>
    <message>
        <location filename="../app/run_actions.cc" line="+76"/>
        <source>&amp;Detect...</source>
        <translation>检测(&amp;D)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Detect the blobs in both cameras&apos; images</source>
        <translation>在两台相机的图像中检测斑点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reconstruct...</source>
        <translation>重建(&amp;R)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reconstruct the 3D tracks from the detections</source>
        <translation>根据检测结果重建三维轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the run; the tracks stay as they were</source>
        <translation>停止运行；轨迹保持原样</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+197"/>
        <source>Detect</source>
        <translation>检测</translation>
    </message>
    <message>
        <location line="-193"/>
        <location line="+224"/>
        <location line="+48"/>
        <source>Reconstruct</source>
        <translation>重建</translation>
    </message>
    <message>
        <location line="-264"/>
        <source>Run Checks</source>
        <translation>运行检查</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Dismiss</source>
        <translation>关闭(&amp;D)</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>%1 stopped: another project was opened.</source>
        <translation>%1 已停止：打开了另一个项目。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Stopping the run...</source>
        <translation>正在停止运行...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>A run is going</source>
        <translation>有任务正在运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 cannot start while another run goes. Cancel it first.</source>
        <translation>另一个任务正在运行，无法开始%1。请先取消它。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot run %1</source>
        <translation>无法运行%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 runs in the background...</source>
        <translation>%1正在后台运行...</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Reconstruct All Frames</source>
        <translation>重建所有帧</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Reconstructing all frames replaces the tracks, and with them %n edit(s) made by hand since the last run.</source>
        <translation>
            <numerusform>重建所有帧会替换轨迹，以及自上次运行以来手动进行的 %n 处编辑。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Verified tracks are kept: mark the ones you checked with Tracks &gt; Mark Verified (V) first. Edit &gt; Undo brings the current tracks back after the run.</source>
        <translation>已核验的轨迹会保留：请先用 轨迹 &gt; 标记为已核验 (V) 标记您检查过的轨迹。运行后，编辑 &gt; 撤销 可以恢复当前的轨迹。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Reconstruct</source>
        <translation>重建(&amp;R)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot detect</source>
        <translation>无法检测</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Detection needs the left and right images: open a project with images first.</source>
        <translation>检测需要左右图像：请先打开包含图像的项目。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Reconstruction needs a calibration: open a project or a calibration first.</source>
        <translation>重建需要标定：请先打开项目或标定文件。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Blobs can be detected only in images: open a project with images first.</source>
        <translation>只能在图像中检测斑点：请先打开包含图像的项目。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot reconstruct</source>
        <translation>无法重建</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>%1 failed; nothing was changed.</source>
        <translation>%1失败；未做任何更改。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 failed</source>
        <translation>%1失败</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 failed:

%2

Nothing was changed.</source>
        <translation>%1失败：

%2

未做任何更改。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 cancelled; the tracks stay as they were.</source>
        <translation>%1已取消；轨迹保持原样。</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Reconstructed: %n track(s).</source>
        <translation>
            <numerusform>已重建：%n 条轨迹。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n detection(s) of verified tracks were left out.</source>
        <translation>
            <numerusform>已排除已核验轨迹的 %n 个检测结果。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Detected %1 blobs on the left, %2 on the right.</source>
        <translation>检测到左侧 %1 个斑点，右侧 %2 个。</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>%1 looks wrong in %n way(s); the result is in, but check it:</source>
        <translation>
            <numerusform>%1 有 %n 处看起来不对；结果已载入，但请检查：</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: see Run Checks.</source>
        <translation>%1：请查看运行检查。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Unreadable frames skipped</source>
        <translation>已跳过无法读取的帧</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n frame(s) could not be read and have no detections:</source>
        <translation>
            <numerusform>%n 帧无法读取，没有检测结果：</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::RunProgressWidget</name>
    <message>
        <location filename="../widgets/panels/run_progress_widget.cc" line="+19"/>
        <source>%1 s left</source>
        <translation>剩余 %1 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 min %2 s left</source>
        <translation>剩余 %1 分 %2 秒</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Reconstructing: frame 0000 of 0000, 00.0 frames/s, 00 min 00 s left</source>
        <translation>正在重建：第 0000/0000 帧，00.0 帧/秒，剩余 00 分 00 秒</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Estimating the background</source>
        <translation>正在估计背景</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detecting blobs</source>
        <translation>正在检测斑点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reconstructing</source>
        <translation>正在重建</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Writing</source>
        <translation>正在写入</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rendering</source>
        <translation>正在渲染</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: starting...</source>
        <translation>%1：正在启动...</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>: frame %1 of %2</source>
        <translation>：第 %1/%2 帧</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>, %1 frames/s</source>
        <translation>，%1 帧/秒</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ScaleCheckDialog</name>
    <message>
        <location filename="../app/scale_check_dialog.cc" line="+56"/>
        <source>Check Scale</source>
        <translation>检查尺度</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Frame %1</source>
        <translation>第 %1 帧</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Measure</source>
        <translation>测量(&amp;M)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Click point A, then point B, in the left image and the same two points in the right image.</source>
        <translation>在左图像中依次点击点 A 和点 B，再在右图像中点击相同的两个点。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Clear Points</source>
        <translation>清除点(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>View:</source>
        <translation>视图：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>True distance A–B:</source>
        <translation>A–B 真实距离：</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>Measured %1 %2 for a true %3 %2: the scale is off by %4 %.</source>
        <translation>测得 %1 %2，真实值为 %3 %2：尺度偏差 %4 %。</translation>
    </message>
</context>
<context>
    <name>swarmtrack::StageText</name>
    <message>
        <location filename="../widgets/document/error_text.cc" line="+13"/>
        <source>background estimation</source>
        <translation>背景估计</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>detection</source>
        <translation>检测</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reconstruction</source>
        <translation>重建</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rendering</source>
        <translation>渲染</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>writing</source>
        <translation>写入</translation>
    </message>
</context>
<context>
    <name>swarmtrack::StatisticsPanel</name>
    <message>
        <location filename="../widgets/panels/statistics_panel.cc" line="+59"/>
        <source>Track lengths</source>
        <translation>轨迹长度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed per frame</source>
        <translation>每帧速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Objects and blobs per frame</source>
        <translation>每帧目标与斑点数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Lengths</source>
        <translation>长度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Counts</source>
        <translation>数量</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Tracks</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>length up to (frames)</source>
        <translation>长度上限（帧）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tracks</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>median</source>
        <translation>中位数</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>10-90 %</source>
        <translation>10–90 %</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>units</source>
        <translation>单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+36"/>
        <source>frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <location line="-34"/>
        <source>speed (%1/frame)</source>
        <translation>速度（%1/帧）</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>reconstructed objects</source>
        <translation>重建目标</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>blobs, left</source>
        <translation>斑点（左）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>blobs, right</source>
        <translation>斑点（右）</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>count</source>
        <translation>数量</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TimelinePanel</name>
    <message>
        <location filename="../widgets/panels/timeline_panel.cc" line="+144"/>
        <source>Current frame</source>
        <translation>当前帧</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> fps</source>
        <translation> 帧/秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Playback rate in frames per second</source>
        <translation>播放速率（帧/秒）</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+95"/>
        <source>&amp;Play</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <location line="-92"/>
        <source>Play or pause (Space)</source>
        <translation>播放或暂停（空格键）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Previous Frame</source>
        <translation>上一帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next Frame</source>
        <translation>下一帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back Ten Frames</source>
        <translation>后退十帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Forward Ten Frames</source>
        <translation>前进十帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First Frame</source>
        <translation>第一帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last Frame</source>
        <translation>最后一帧</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>/ %1</source>
        <translation>/ %1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackDiagnosisModel</name>
    <message>
        <location filename="../widgets/panels/evaluation_panel.cc" line="-654"/>
        <source>Complete</source>
        <translation>完整</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Correct</source>
        <translation>正确</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duplicate</source>
        <translation>重复</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>False</source>
        <translation>错误</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Follows one object throughout</source>
        <translation>全程跟随同一目标</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Incomplete: covers %1 of %2 frames</source>
        <translation>不完整：覆盖 %2 帧中的 %1 帧</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Duplicate of track %1</source>
        <translation>与轨迹 %1 重复</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Switches objects at frame %1</source>
        <translation>在第 %1 帧切换到另一目标</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Strays from its object on %n frame(s), first at frame %1</source>
        <translation>
            <numerusform>有 %n 帧偏离其目标，首次在第 %1 帧</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ghost: no object</source>
        <translation>幽灵轨迹：无对应目标</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Track %1 follows object %2 on every frame, from the object&apos;s first frame to its last.</source>
        <translation>轨迹 %1 在每一帧都跟随目标 %2，从该目标的第一帧到最后一帧。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Track %1 follows object %2 on every frame it has, but has only %3 of the object&apos;s %4 frames: the rest is missing or in other tracks.</source>
        <translation>轨迹 %1 在其每一帧都跟随目标 %2，但只有该目标 %4 帧中的 %3 帧：其余缺失或在其他轨迹中。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Track %1 follows object %2, but from frame %3 on, those frames of the object already belong to track %4.</source>
        <translation>轨迹 %1 跟随目标 %2，但从第 %3 帧起，该目标的这些帧已属于轨迹 %4。</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>Track %1 follows object %2, then object %3 from frame %4 (%n change(s) of object in all).</source>
        <translation>
            <numerusform>轨迹 %1 先跟随目标 %2，从第 %4 帧起跟随目标 %3（共切换目标 %n 次）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Track %1 is on object %2 on %3 of its %4 frames. On %n frame(s), first at frame %5, it is near no object: a wrong point there, often a wrong stereo pairing.</source>
        <translation>
            <numerusform>轨迹 %1 在其 %4 帧中有 %3 帧位于目标 %2 上。有 %n 帧（首次在第 %5 帧）不靠近任何目标：该处的点有误，常见原因是立体配对错误。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Track %1 is near no object of the ground truth on any of its frames: it follows something that is not there.</source>
        <translation>轨迹 %1 在任何一帧都不靠近真值中的目标：它跟随的东西并不存在。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Paper&apos;s verdict: Complete (correct, and on exactly its object&apos;s frames).</source>
        <translation>论文判定：完整（正确，且恰好覆盖其目标的所有帧）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper&apos;s verdict: Correct (within kappa of one object on every frame), not complete.</source>
        <translation>论文判定：正确（每一帧都在同一目标的 kappa 范围内），但不完整。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper&apos;s verdict: Duplicate (each frame of an object counts for one track only), scored as false.</source>
        <translation>论文判定：重复（目标的每一帧只计入一条轨迹），按错误计分。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Paper&apos;s verdict: False (not within kappa of one object on every frame), however many frames are right.</source>
        <translation>论文判定：错误（并非每一帧都在同一目标的 kappa 范围内），无论有多少帧是对的。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Click to go to frame %1.</source>
        <translation>点击跳转到第 %1 帧。</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>What it does</source>
        <translation>轨迹表现</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Object</source>
        <translation>目标</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>What the track does against the ground truth, whose tracks are the objects. Hover over a row for details and the paper&apos;s verdict: Correct means within kappa of one object on every frame, Complete also on exactly that object&apos;s frames; any other track is False, or Duplicate when another track already holds those frames.</source>
        <translation>轨迹相对真值的表现，真值中的轨迹即目标。将鼠标悬停在某行上可查看详情和论文判定：正确表示每一帧都在同一目标的 kappa 范围内，完整表示还恰好覆盖该目标的所有帧；其他轨迹为错误，若这些帧已属于另一条轨迹则为重复。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The ground-truth object (track) it follows; for a track with errors, the one it is close to on most frames</source>
        <translation>它跟随的真值目标（轨迹）；对有错误的轨迹，是它在最多帧中靠近的那个目标</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Frames within kappa of that object / frames of the track</source>
        <translation>在该目标 kappa 范围内的帧数 / 轨迹帧数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean distance to the object over the matched frames</source>
        <translation>匹配帧上到目标的平均距离</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where the track goes wrong: the frame of its first switch, its first point near no object, or the first frame another track already holds</source>
        <translation>轨迹出错的位置：首次切换目标的帧、首个不靠近任何目标的点，或首个已属于另一条轨迹的帧</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>Track</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Matched</source>
        <translation>匹配</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First error</source>
        <translation>首个错误</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean dist.</source>
        <translation>平均距离</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean dist. (%1)</source>
        <translation>平均距离（%1）</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackDisplay</name>
    <message>
        <location filename="../widgets/scene/track_display.cc" line="+261"/>
        <source>units</source>
        <translation>单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed
(%1/frame)</source>
        <translation>速度
（%1/帧）</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackLanesWidget</name>
    <message>
        <location filename="../widgets/panels/timeline_panel.cc" line="-163"/>
        <source>Select tracks to see when they are present</source>
        <translation>选择轨迹以查看其出现的时间段</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>+%1 more</source>
        <translation>另有 %1 条</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackTableModel</name>
    <message>
        <location filename="../widgets/panels/track_table_model.cc" line="+235"/>
        <source>Track %1 is verified: a person checked all of its points.</source>
        <translation>轨迹 %1 已核验：其所有点都经人工核验。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track %1 is partly verified: %2 of its %3 points are checked.</source>
        <translation>轨迹 %1 部分已核验：%3 个点中有 %2 个已核验。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Track %1 is not verified yet.</source>
        <translation>轨迹 %1 尚未核验。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Id</source>
        <translation>编号</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Label</source>
        <translation>标签</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First</source>
        <translation>首帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last</source>
        <translation>末帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length</source>
        <translation>长度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reproj. error</source>
        <translation>重投影误差</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Flags</source>
        <translation>标记</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Track id, stable across edits</source>
        <translation>轨迹编号，编辑后保持不变</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verified: ✓ when a person checked every point (Tracks &gt; Mark Verified, V), a faint (✓) when only some points are checked. Re-runs keep verified tracks.</source>
        <translation>已核验：✓ 表示每个点都经人工核验（轨迹 &gt; 标记为已核验，V），浅色 (✓) 表示只有部分点已核验。重新运行会保留已核验的轨迹。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>First frame in which the track is present</source>
        <translation>轨迹出现的第一帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last frame in which the track is present</source>
        <translation>轨迹出现的最后一帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Number of frames with a point</source>
        <translation>含有点的帧数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean 3D speed, in world units per frame</source>
        <translation>平均三维速度（世界单位/帧）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean distance in pixels between the 3D point&apos;s projections and the image positions it was made from</source>
        <translation>三维点的投影与其来源图像位置之间的平均距离（像素）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Flags of any point: manual, interpolated, one_view (seen by one camera), verified</source>
        <translation>任一点的标记：manual（手动）、interpolated（插值）、one_view（仅一台相机可见）、verified（已核实）</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackTablePanel</name>
    <message>
        <location filename="../widgets/panels/track_table_panel.cc" line="+27"/>
        <source>Filter by id, label or flags</source>
        <translation>按编号、标签或标记筛选</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shows only the tracks whose id, label or flags contain the text. Selected tracks stay selected while the filter hides them, so tracks found one after another can be merged or swapped.</source>
        <translation>只显示编号、标签或标记包含该文本的轨迹。被过滤隐藏的已选轨迹仍保持选中，因此可以合并或交换依次找到的轨迹。</translation>
    </message>
</context>
</TS>
